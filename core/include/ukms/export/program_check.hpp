#pragma once
// Checks that exporters share: a program's joint solutions must reach its poses,
// since configuration data and joint moves are written from the joints while
// Cartesian targets are written from the poses.

#include "ukms/base/expected.hpp"
#include "ukms/export/program.hpp"

namespace ukms {

/// The program's chain carrying the program's tool (flange_T_tool).
Chain program_chain(const Program& program);

/// Fails when forward kinematics of a move's joints (or a circular move's via
/// joints) is further than `tolerance_mm` / `tolerance_rad` from its pose; the
/// error names the move, the target and the distance.
Status check_solutions(const Program& program, double tolerance_mm = 0.01,
                       double tolerance_rad = 1e-5);

/// Fails unless the chain is a six-axis arm with six revolute joints (what the
/// FANUC, ABB and KUKA exporters write); `vendor` names the exporter in the error.
Status check_six_axis_arm(const Program& program, std::string_view vendor);

}  // namespace ukms
