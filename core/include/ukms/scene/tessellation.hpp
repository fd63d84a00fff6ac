#pragma once
// Tessellation of basic solids, shared by object plugins (ours and third parties').
// All sizes in mm; `segments` is the number of facets around an axis.

#include "ukms/scene/mesh.hpp"

namespace ukms::tessellate {

/// Box centred on the origin: width along x, depth along y, height along z.
void box(Mesh& out, double width, double depth, double height, const Pose& T = Pose::Identity());
/// Frustum along +z from z = 0 to z = height, radius r0 at the bottom and r1 at the
/// top (r1 = r0 for a cylinder, 0 for a cone), capped, smooth side normals.
void frustum(Mesh& out, double r0, double r1, double height, int segments = 32,
             const Pose& T = Pose::Identity());
/// Sphere centred on the origin, smooth normals.
void sphere(Mesh& out, double radius, int segments = 32, const Pose& T = Pose::Identity());
/// Three unlit axis lines of length `length` from the origin (x, y, z).
void axes(Mesh& out, double length, const Pose& T = Pose::Identity());
/// A cylinder between two points (for link bodies), radius r.
void rod(Mesh& out, const Vector3& from, const Vector3& to, double radius, int segments = 16);

/// A sensible segment count for a radius (mm) on screen-sized scenes: 12 to 64.
int segments_for_radius(double radius);

}  // namespace ukms::tessellate
