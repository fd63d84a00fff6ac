#pragma once
// KUKA KRL programs (NAME.src + NAME.dat): notes/pendant-formats.md section 1.3.

#include <vector>

#include "ukms/base/expected.hpp"
#include "ukms/export/exporter.hpp"

namespace ukms::kuka {

/// Settings (ExportOptions::settings), all optional:
///   kuka.frames          controller | inline (controller): $TOOL = TOOL_DATA[n] and
///                        $BASE = BASE_DATA[m], or the frames' values written inline
///   kuka.tool_axis       z | x (z): x turns every tool frame so that its z axis (the
///                        modelled tool direction) becomes KUKA's tool direction x
///   kuka.elbow_polarity  1 | -1 (1): -1 swaps S bit 1 for unusual geometry
///   kuka.max_lines       20..100000 (1400): .src lines per program before splitting
Expected<std::vector<ExportedFile>> write_krl(const Program& program, const ExportOptions& options);

}  // namespace ukms::kuka
