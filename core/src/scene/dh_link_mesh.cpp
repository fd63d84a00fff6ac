#include "ukms/scene/dh_link_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "ukms/scene/tessellation.hpp"

namespace ukms {

double automatic_link_radius(const Chain& chain) {
  double reach = 0.0;
  for (const DhRow& r : chain.rows()) reach += std::abs(r.d) + std::abs(r.a);
  return std::clamp(0.04 * reach, 8.0, 120.0);
}

Mesh dh_link_mesh(const Chain& chain, int link, double radius) {
  Mesh m;
  if (link < 0 || link > chain.dof() || !(radius > 0.0)) return m;
  const int segments = tessellate::segments_for_radius(radius);
  if (link == 0) {  // pedestal under frame 0
    tessellate::frustum(m, 1.8 * radius, 1.8 * radius, radius, segments,
                        make_pose(Vector3(0, 0, -radius)));
  } else {
    // Frame i = corner * Tx(a) * Rx(alpha) with corner = frame (i-1) * Rz(theta) * Tz(d):
    // in frame i the corner is at (-a, 0, 0) and frame i-1's origin at
    // corner - d * z_{i-1}, where z_{i-1} = (0, sin alpha, cos alpha).
    const DhRow& row = chain.row(link - 1);
    const double a = row.a, d = row.d;
    const Vector3 corner(-a, 0.0, 0.0);
    const Vector3 z_prev(0.0, std::sin(row.alpha), std::cos(row.alpha));
    const Vector3 previous = corner - d * z_prev;
    const double body = 0.75 * radius;
    tessellate::rod(m, previous, corner, body, segments);
    tessellate::rod(m, corner, Vector3::Zero(), body, segments);
    if (std::abs(d) > 1e-9 && std::abs(a) > 1e-9)
      tessellate::sphere(m, body, segments, make_pose(corner));
  }
  if (link < chain.dof()) {  // the axis of joint link+1 is z_link
    const double h = 2.2 * radius;
    if (chain.row(link).type == JointType::revolute)
      tessellate::frustum(m, radius, radius, h, segments, make_pose(Vector3(0, 0, -h / 2)));
    else
      tessellate::box(m, 1.6 * radius, 1.6 * radius, h);
  } else {  // flange and tool centre point
    tessellate::frustum(m, radius, radius, 0.3 * radius, segments,
                        make_pose(Vector3(0, 0, -0.3 * radius)));
    const Pose& tool = chain.flange_T_tool();
    if (tool.translation().norm() > 1e-9)
      tessellate::rod(m, Vector3::Zero(), tool.translation(), 0.3 * radius, segments);
    tessellate::axes(m, 3.0 * radius, tool);
  }
  return m;
}

}  // namespace ukms
