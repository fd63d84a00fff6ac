#include "ukms/kinematics/jacobian.hpp"

#include <cassert>

#include "dh_frame.hpp"
#include "ukms/base/cpu_dispatch.hpp"

namespace ukms {

// One pass over the DH rows with forward kinematics' arithmetic (no 4x4 products, no
// libm): the numeric IK solver calls this once per iteration.
UKMS_CPU_DISPATCH
Jacobian jacobian(const Chain& chain, const JointVector& q, Pose& base_T_tool) {
  assert(q.size() == chain.dof() && "jacobian(): joint count differs from the chain");
  const int n = chain.dof();
  detail::JointTerms terms;
  detail::fill_joint_terms(chain, q, terms);
  // Axis z_{i-1} and origin o_{i-1} of each joint, then the tool point.
  Vector3 axis[kMaxJoints], origin[kMaxJoints];
  detail::Frame f = detail::identity_frame();
  for (int i = 0; i < n; ++i) {
    axis[i] = f.z;
    origin[i] = f.p;
    detail::apply_joint(f, chain, terms, i);
  }
  base_T_tool = f.times(chain.flange_T_tool());
  const Vector3 p = base_T_tool.translation();
  Jacobian J(6, n);
  for (int i = 0; i < n; ++i) {
    if (chain.row(i).type == JointType::revolute) {
      J.block<3, 1>(0, i) = axis[i].cross(p - origin[i]);
      J.block<3, 1>(3, i) = axis[i];
    } else {
      J.block<3, 1>(0, i) = axis[i];
      J.block<3, 1>(3, i).setZero();
    }
  }
  return J;
}

UKMS_CPU_DISPATCH
Jacobian jacobian(const Chain& chain, const JointVector& q) {
  Pose unused;
  return jacobian(chain, q, unused);
}

}  // namespace ukms
