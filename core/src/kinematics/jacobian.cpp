#include "ukms/kinematics/jacobian.hpp"

#include <cassert>

#include "ukms/kinematics/forward.hpp"

namespace ukms {

Jacobian jacobian(const Chain& chain, const JointVector& q, Pose& base_T_tool) {
  assert(q.size() == chain.dof() && "jacobian(): joint count differs from the chain");
  const int n = chain.dof();
  // Axis z_{i-1} and origin o_{i-1} of each joint, then the tool point.
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints + 1> z(3, n), o(3, n);
  Pose T = Pose::Identity();
  for (int i = 0; i < n; ++i) {
    z.col(i) = T.linear().col(2);
    o.col(i) = T.translation();
    T = T * dh_transform(chain, i, q[i]);
  }
  base_T_tool = T * chain.flange_T_tool();
  const Vector3 p = base_T_tool.translation();
  Jacobian J(6, n);
  for (int i = 0; i < n; ++i) {
    const Vector3 zi = z.col(i);
    if (chain.row(i).type == JointType::revolute) {
      J.block<3, 1>(0, i) = zi.cross(p - o.col(i));
      J.block<3, 1>(3, i) = zi;
    } else {
      J.block<3, 1>(0, i) = zi;
      J.block<3, 1>(3, i).setZero();
    }
  }
  return J;
}

Jacobian jacobian(const Chain& chain, const JointVector& q) {
  Pose unused;
  return jacobian(chain, q, unused);
}

}  // namespace ukms
