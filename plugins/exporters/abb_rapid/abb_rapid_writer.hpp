#pragma once
// ABB RAPID program modules (.mod): notes/pendant-formats.md section 1.2.

#include <vector>

#include "ukms/base/expected.hpp"
#include "ukms/export/exporter.hpp"

namespace ukms::abb {

/// Settings (ExportOptions::settings), all optional:
///   abb.confl           on | off (on): ConfL \On stops a linear move whose configuration changes
///   abb.elbow_polarity  1 | -1 (1): -1 swaps the elbow bit of cfx for unusual geometry
///   abb.tool_mass       1..1000 kg (1): tload mass of the written tooldata
///   abb.joint_speed     1..10000 mm/s (1000): TCP speed of a joint move at 100 %
///   abb.max_lines       20..100000 (5000): lines per module before splitting
Expected<std::vector<ExportedFile>> write_mod(const Program& program, const ExportOptions& options);

}  // namespace ukms::abb
