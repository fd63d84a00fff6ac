#pragma once
// The target point object type: the core's TargetPoint (pose = origin in the robot
// base frame, stored joints, pinned configuration, motion attributes) with its
// picture: a small triad, so the tool orientation the point asks for is visible,
// and a marker sphere at the point.

#include "ukms/scene/target_point.hpp"

namespace ukms::primitives {

class TargetPointObject final : public TargetPoint {
 public:
  TargetPointObject();

  /// Length of the drawn axes (mm) and radius of the marker (mm).
  static constexpr double kAxisLength = 60.0;
  static constexpr double kMarkerRadius = 8.0;

 private:
  Mesh do_tessellate() const override;
};

}  // namespace ukms::primitives
