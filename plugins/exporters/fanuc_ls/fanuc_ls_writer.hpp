#pragma once
// FANUC TP ASCII listing (.LS) text: notes/pendant-formats.md section 1.1.

#include <vector>

#include "ukms/base/expected.hpp"
#include "ukms/export/exporter.hpp"

namespace ukms::fanuc {

/// Settings (ExportOptions::settings), all optional:
///   fanuc.j23_coupling   -1, 0, 1 (0): controller J3 = J3 - factor * J2
///   fanuc.flip_when      j5-positive | j5-negative (j5-positive): when CONFIG says F
///   fanuc.turn_joints    1,4,6 | 4,5,6 (1,4,6): joints of the three turn numbers
///   fanuc.elbow_polarity 1 | -1 (1): -1 swaps U and D for unusual geometry
///   fanuc.name_length    8..36 (8): longest program name
///   fanuc.max_lines      10..9999 (9999): /MN lines per program before splitting
Expected<std::vector<ExportedFile>> write_ls(const Program& program, const ExportOptions& options);

}  // namespace ukms::fanuc
