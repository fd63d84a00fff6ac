#pragma once
// Whether a move's target is written as joint values or as a Cartesian target with
// configuration data (docs/exporters.md, "Joint moves" and "Wrist-singular targets").

#include "ukms/export/program.hpp"

namespace ukms {

/// Within this angle (deg) of parallel J4 and J6 axes a pose no longer fixes the
/// wrist: at 0.1 deg an orientation printed to 0.001 deg moves J4 and J6 by up to
/// 0.6 deg, and at 0 the controller may split the turn between them any way and
/// take either J5 sign, whatever the configuration data says.
inline constexpr double kWristSingularDeg = 0.1;

/// True when the J4 and J6 axes (z of DH frames 3 and 5) at `q` (DH values) are
/// within kWristSingularDeg of parallel. False for a chain of fewer than 6 joints.
bool wrist_singular(const Chain& chain, const JointVector& q);

/// A joint move is written as joints unless `cartesian` is set, and then still as
/// joints when its target is wrist-singular (the exact solution rather than a target
/// the controller may solve differently). Linear and circular moves: never.
bool writes_joint_form(const Chain& chain, const ProgramMove& move, bool cartesian);

}  // namespace ukms
