#pragma once
// One inverse-kinematics problem, prepared once per solve call: the chain, its joint
// limits in a flat form, the target and the weights of the error.

#include <array>
#include <string>

#include "ukms/base/expected.hpp"
#include "ukms/kinematics/chain.hpp"
#include "ukms/solve/ik_options.hpp"

namespace ukms::numeric {

struct ProblemJoint {
  bool revolute = true;
  double min = 0.0, max = 0.0;  ///< limits of q (rad or mm)
  /// Multiplies the normalised step: 1 for revolute joints, the length scale (mm)
  /// for prismatic ones, so that damping treats 1 rad and `length_scale` mm alike.
  double step_scale = 1.0;
};

struct IkProblem {
  const Chain* chain = nullptr;  ///< the chain solved; it outlives the solve call
  int dof = 0;
  std::array<ProblemJoint, kMaxJoints> joints;
  Matrix3 target_R = Matrix3::Identity();  ///< base_T_tool, rotation
  Vector3 target_p = Vector3::Zero();      ///< base_T_tool, translation (mm)
  /// mm of position error that weigh as much as 1 rad of orientation error.
  double length_scale = 1.0;
  /// 1 for full-pose targets, 0 when only the position is matched.
  double orientation_weight = 1.0;
  double position_tolerance_mm = 1e-3;
  double orientation_tolerance_rad = 1e-6;

  /// A joint value moved into the limits: a revolute joint by whole turns where an
  /// equivalent angle fits, else (and for prismatic joints) clamped.
  double place_in_limits(int i, double q) const;
  /// True when `q` of joint i lies within its limits (1e-12 slack).
  bool inside(int i, double q) const {
    const ProblemJoint& j = joints[static_cast<std::size_t>(i)];
    return q >= j.min - 1e-12 && q <= j.max + 1e-12;
  }
};

/// Checks the options an iterative solve depends on; the error names the field.
Expected<bool> check_iterative_options(const Chain& chain, const IkOptions& options);

/// The problem for `base_T_tool` (mm). `position_only` drops the orientation.
IkProblem make_problem(const Chain& chain, const Pose& base_T_tool, const IkOptions& options,
                       bool position_only);

/// The chain's own length scale (mm): the sum of |a|, |d| and the tool offset,
/// at least 1 mm.
double chain_length_scale(const Chain& chain);

}  // namespace ukms::numeric
