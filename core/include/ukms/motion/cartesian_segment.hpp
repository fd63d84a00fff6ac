#pragma once
// The geometry of a Cartesian move: the tool pose as a function of the path fraction
// s in [0, 1]. Linear moves run on the straight line between the two tool centre
// points; circular moves on the circle through the start, the auxiliary (via)
// point and the end. Orientation goes from start to end by quaternion slerp over s
// (the via point's orientation is not used; its position is).

#include "ukms/base/expected.hpp"
#include "ukms/math/types.hpp"

namespace ukms {

class CartesianSegment {
 public:
  /// Straight line from start to end (base frame, mm).
  static CartesianSegment linear(const Pose& start, const Pose& end);
  /// Arc from start through via to end. Fails when the three positions are
  /// collinear or two coincide (within 1e-6 mm).
  static Expected<CartesianSegment> circular(const Pose& start, const Pose& via, const Pose& end);

  /// Tool pose at fraction s (clamped to [0, 1]).
  Pose pose_at(double s) const;
  /// Path length of the tool centre point (mm) and total rotation of the tool (rad).
  double length_mm() const { return length_mm_; }
  double rotation_rad() const { return rotation_rad_; }
  /// Circular moves: the fraction at which the arc passes the via point; else -1.
  double via_fraction() const { return via_fraction_; }
  bool is_circular() const { return circular_; }

 private:
  CartesianSegment() = default;
  Eigen::Quaterniond q_start_, q_end_;
  Vector3 p_start_, p_end_;
  // Circle: centre, radius, in-plane unit vectors u (to the start) and v, arc angle.
  Vector3 centre_, u_, v_;
  double radius_ = 0.0, arc_rad_ = 0.0;
  double length_mm_ = 0.0, rotation_rad_ = 0.0, via_fraction_ = -1.0;
  bool circular_ = false;
};

}  // namespace ukms
