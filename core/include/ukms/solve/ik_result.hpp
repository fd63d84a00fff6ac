#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ukms/kinematics/configuration.hpp"

namespace ukms {

enum class IkStatus { ok, unreachable, singular, no_convergence, invalid_input, unsupported };
std::string_view to_string(IkStatus s);

/// Per-solution flags (a bit set).
enum IkFlag : std::uint32_t {
  kWristSingular = 1u << 0,     ///< theta5 ~ 0 or ~ +-180: theta4 and theta6 coupled
  kShoulderSingular = 1u << 1,  ///< wrist centre on the joint-1 axis: theta1 free
  kElbowSingular = 1u << 2,     ///< arm fully stretched or folded
  kOutsideLimits = 1u << 3,     ///< see IkSolution::joints_outside_limits
};
/// Flag names as the CLI and JSON print them: "wrist_singular", ...
std::vector<std::string> flag_names(std::uint32_t flags);

struct IkSolution {
  JointVector joints;           ///< rad or mm, chain.dof() entries, never NaN
  Configuration configuration;  ///< A, E, W where defined
  std::uint32_t flags = 0;
  std::vector<int> joints_outside_limits;  ///< 0-based joint indices
  double position_error_mm = 0.0;          ///< |FK(joints) - target|
  double orientation_error_rad = 0.0;
};

struct IkResult {
  IkStatus status = IkStatus::ok;
  std::string message;  ///< why, for any status but ok (may explain ok too)
  std::vector<IkSolution> solutions;
  int iterations = 0;  ///< numeric solvers
  int restarts = 0;    ///< numeric solvers
  /// Best pose error reached (numeric solvers on no_convergence).
  double best_position_error_mm = 0.0;
  double best_orientation_error_rad = 0.0;
  /// The joint values (rad or mm) of that best residual, for a caller who wants the
  /// closest pose anyway (numeric solvers on no_convergence; else empty). Never NaN.
  JointVector best_joints;
};

}  // namespace ukms
