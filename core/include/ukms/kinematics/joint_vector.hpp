#pragma once

#include <Eigen/Core>

namespace ukms {

/// The most joints a chain may have. Part of the plugin ABI (JointVector's size).
inline constexpr int kMaxJoints = 12;

/// Joint values of a chain, (dof x 1): radians for revolute joints, millimetres for
/// prismatic ones. Storage is inline (no heap), so solvers can return many cheaply.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;

}  // namespace ukms
