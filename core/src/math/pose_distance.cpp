#include "ukms/math/types.hpp"

namespace ukms {

PoseDistance pose_distance(const Pose& a, const Pose& b) {
  PoseDistance d;
  d.position_mm = (a.translation() - b.translation()).norm();
  // Angle of a^-1 b from its quaternion: accurate near 0 (acos of the trace is not).
  Eigen::Quaterniond q(a.linear().transpose() * b.linear());
  d.orientation_rad = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
  return d;
}

}  // namespace ukms
