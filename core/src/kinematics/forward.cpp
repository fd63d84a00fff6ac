#include "ukms/kinematics/forward.hpp"

#include <cassert>
#include <cmath>

namespace ukms {
namespace {

// The running product R, p times one DH transform, written out column by column:
// ~40 flops and one sincos per joint, no 4x4 products (the FK benchmark's budget).
struct Frame {
  Vector3 x, y, z, p;

  void apply(const Chain& chain, int i, double q) {
    const DhRow& r = chain.row(i);
    const bool revolute = r.type == JointType::revolute;
    const double theta = revolute ? r.theta + q : r.theta;
    const double d = revolute ? r.d : r.d + q;
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = chain.cos_alpha(i), sa = chain.sin_alpha(i);
    const Vector3 x_new = ct * x + st * y;
    const Vector3 y_rot = ct * y - st * x;
    p += d * z + r.a * x_new;
    const Vector3 z_old = z;
    x = x_new;
    y = ca * y_rot + sa * z_old;
    z = ca * z_old - sa * y_rot;
  }

  Pose pose() const {
    Pose out = Pose::Identity();
    out.linear().col(0) = x;
    out.linear().col(1) = y;
    out.linear().col(2) = z;
    out.translation() = p;
    return out;
  }
};

Frame identity_frame() {
  return {Vector3::UnitX(), Vector3::UnitY(), Vector3::UnitZ(), Vector3::Zero()};
}

}  // namespace

Pose forward_kinematics_flange(const Chain& chain, const JointVector& q) {
  assert(q.size() == chain.dof() && "forward_kinematics(): joint count differs from the chain");
  Frame f = identity_frame();
  for (int i = 0; i < chain.dof(); ++i) f.apply(chain, i, q[i]);
  return f.pose();
}

Pose forward_kinematics(const Chain& chain, const JointVector& q) {
  return forward_kinematics_flange(chain, q) * chain.flange_T_tool();
}

void link_frames(const Chain& chain, const JointVector& q, std::vector<Pose>& out) {
  assert(q.size() == chain.dof() && "link_frames(): joint count differs from the chain");
  out.resize(static_cast<std::size_t>(chain.dof()) + 2);
  Frame f = identity_frame();
  out[0] = Pose::Identity();
  for (int i = 0; i < chain.dof(); ++i) {
    f.apply(chain, i, q[i]);
    out[static_cast<std::size_t>(i) + 1] = f.pose();
  }
  out.back() = out[static_cast<std::size_t>(chain.dof())] * chain.flange_T_tool();
}

Pose dh_transform(const Chain& chain, int i, double q) {
  Frame f = identity_frame();
  f.apply(chain, i, q);
  return f.pose();
}

}  // namespace ukms
