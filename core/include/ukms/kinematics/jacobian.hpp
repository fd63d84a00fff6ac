#pragma once

#include "ukms/kinematics/chain.hpp"

namespace ukms {

/// (6 x dof): rows 0-2 linear velocity of the tool point (mm per rad or mm per mm),
/// rows 3-5 angular velocity (rad per rad, 0 for prismatic joints), in the base frame.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

/// Geometric Jacobian at the tool centre point.
Jacobian jacobian(const Chain& chain, const JointVector& q);

/// The tool pose and the Jacobian in one pass (what iterative solvers need).
Jacobian jacobian(const Chain& chain, const JointVector& q, Pose& base_T_tool);

}  // namespace ukms
