#pragma once
// Link geometry generated from DH parameters, for robot families that have no CAD
// meshes (robot.dh, robot.gpf, third-party families): a cylinder per joint axis
// (a box for a prismatic joint) and a rod along each offset d and length a.

#include "ukms/kinematics/chain.hpp"
#include "ukms/scene/mesh.hpp"

namespace ukms {

/// A link radius (mm) that suits the robot's size: 4 % of the sum of |d| and |a|,
/// clamped to [8, 120] mm.
double automatic_link_radius(const Chain& chain);

/// The mesh of link `link` (0 = base .. dof = flange) in DH frame `link` (mm):
/// - the rods from the previous joint's origin along d_i (on z_{i-1}) and then a_i
///   (on x_i) to this frame's origin (links 1..dof);
/// - the axis of the next joint, along z_link, centred on the origin (links 0..dof-1);
/// - link 0 also a pedestal, the flange a disk and the tool centre point's triad.
/// `radius` > 0 (mm). An out-of-range link gives an empty mesh.
Mesh dh_link_mesh(const Chain& chain, int link, double radius);

}  // namespace ukms
