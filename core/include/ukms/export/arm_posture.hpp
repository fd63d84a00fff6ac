#pragma once
// The vendor-neutral posture of a six-axis arm, computed from the geometry of the
// joint solution (notes/pendant-formats.md section 1.7). Exporters map it to each
// vendor's configuration data (FANUC CONFIG, ABB cfx, KUKA S).

#include "ukms/kinematics/chain.hpp"

namespace ukms {

struct ArmPosture {
  /// False when the chain has not the shape (not six joints, or one of them
  /// prismatic); the other fields are then meaningless.
  bool valid = false;
  /// The wrist centre W is behind the J1 axis: (W - O1) . x1 < 0, x1 being the
  /// horizontal direction from the J1 axis to the J2 axis at the current J1.
  bool behind = false;
  /// The elbow lies above the shoulder-wrist line of the arm as seen facing its
  /// forward direction: sign(((O3 - O2) x (W - O2)) . (z0 x x1)) > 0. Equivalent to
  /// comparing J3 with the angle at which O2, O3 and W are collinear.
  bool elbow_up = true;
  /// W on the J1 axis (shoulder singularity): `behind` is then false, whatever the
  /// round-off (either reading describes the same pose).
  bool shoulder_singular = false;
  /// O2, O3 and W collinear (elbow singularity): `elbow_up` is then true, likewise.
  /// Some chains are elbow-singular everywhere (an upper arm along the line to the
  /// wrist); their posture flags stay fixed.
  bool elbow_singular = false;
};

/// Frames: O1 = origin of DH frame 0 (J1 axis along z0), O2 = origin of frame 1
/// (on the J2 axis), O3 = origin of frame 2 (on the J3 axis), W = origin of frame 4
/// (the wrist centre for the usual spherical wrist). `q` in DH joint values.
ArmPosture arm_posture(const Chain& chain, const JointVector& q);

/// Revolute joint values (rad) rounded to 1e-6 deg, so that flags depending on a
/// joint's sign, quadrant or turn do not flip on round-off at exact boundaries
/// (J6 = 180 deg, J5 = 0). Exporters and the lint use it alike.
JointVector boundary_stable(const JointVector& rad);

}  // namespace ukms
