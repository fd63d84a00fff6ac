#pragma once
// Level of detail and face culling facts for any object's mesh, the plugin's own
// or a third party's: the renderer knows no object types, so both are derived from
// the triangles alone. GL-free, deterministic.

#include <cstdint>
#include <vector>

#include "ukms/scene/mesh.hpp"

namespace ukms::render {

/// A coarser copy of a mesh by vertex clustering: the mesh's box is cut into
/// `divisions` cells along each axis; the vertices of one cell move to their mean
/// position (so neighbouring triangles keep sharing corners: no cracks); vertices
/// of a cell whose normals face different ways stay apart, with their mean normal
/// (a box keeps its flat faces); triangles with two corners in one cell go. Lines
/// are not part of it. No vertex moves further than one cell's diagonal;
/// `max_displacement` (optional) receives how far the furthest one did move (mm):
/// the error a level of detail is chosen by.
Mesh cluster_vertices(const Mesh& mesh, int divisions, double* max_displacement = nullptr);

/// True when the triangles, with corners welded by position, form closed surfaces
/// whose every edge is used once in each direction and whose enclosed volume is
/// positive: counter-clockwise seen from outside, so back faces can be culled
/// without holes showing. Degenerate triangles are ignored; a mesh without
/// triangles is not closed.
bool is_closed_outward(const Mesh& mesh);

}  // namespace ukms::render
