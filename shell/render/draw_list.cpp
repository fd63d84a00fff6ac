#include "render/draw_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ukms::render {
namespace {

/// The six planes of the view frustum (a x + b y + c z + d >= 0 inside), from the
/// rows of view_proj (Gribb and Hartmann), normalised.
std::array<Eigen::Vector4d, 6> frustum_planes(const Eigen::Matrix4d& m) {
  std::array<Eigen::Vector4d, 6> planes;
  for (int i = 0; i < 3; ++i) {
    planes[std::size_t(2 * i)] = (m.row(3) + m.row(i)).transpose();
    planes[std::size_t(2 * i + 1)] = (m.row(3) - m.row(i)).transpose();
  }
  for (auto& p : planes) {
    const double n = p.head<3>().norm();
    if (n > 0) p /= n;
  }
  return planes;
}

void append(std::vector<std::uint32_t>& out, const std::vector<std::uint32_t>& batch, const DetailLevel& level) {
  out.insert(out.end(), batch.begin() + level.first_index, batch.begin() + level.first_index + level.index_count);
}

/// Where the eye sees from, for telling the faces turned away.
struct Viewpoint {
  bool perspective;
  float eye[3];      ///< world mm (perspective)
  float forward[3];  ///< unit, world (orthographic)
};

/// Appends the level's triangles except those clearly turned away from the eye
/// (counter-clockwise is the front). "Clearly": the angle between the face and the
/// line of sight exceeds ~1e-3 rad, far beyond the rounding of GL's own test, so
/// whatever is left out GL would have culled, and GL still culls the rest.
/// Returns how many triangles were left out.
std::size_t append_facing(std::vector<std::uint32_t>& out, const std::vector<std::uint32_t>& batch,
                          const std::vector<MeshVertex>& vertices, const DetailLevel& level, const Viewpoint& view) {
  constexpr float kSlack2 = 1e-6f;  // (1e-3)^2
  std::size_t left_out = 0;
  const std::uint32_t* tri = batch.data() + level.first_index;
  const std::uint32_t* end = tri + level.index_count;
  for (; tri + 2 < end; tri += 3) {
    const float* a = vertices[tri[0]].position;
    const float* b = vertices[tri[1]].position;
    const float* c = vertices[tri[2]].position;
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const float v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    float d[3];
    for (int k = 0; k < 3; ++k) d[k] = view.perspective ? a[k] - view.eye[k] : view.forward[k];
    const float along = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    const float nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2], dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (along > 0 && along * along > kSlack2 * nn * dd) {
      ++left_out;
      continue;
    }
    out.insert(out.end(), tri, tri + 3);
  }
  return left_out;
}

}  // namespace

void build_draw_list(const GeometryCache& cache, const Camera& camera, double aspect, int height,
                     const DrawOptions& options, std::optional<NodeId> skip, DrawList& out) {
  out.indices.clear();
  out.closed = out.open = out.small_closed = out.small_open = out.transparent = DrawRange{};
  out.objects_drawn = out.objects_culled = out.back_faces_left_out = 0;
  const Eigen::Matrix4d projection = camera.projection_matrix(aspect);
  const auto planes = frustum_planes(projection * camera.view_matrix());
  const Vector3 eye = camera.eye(), forward = camera.forward();
  // Pixels per mm at depth 1 (perspective) or anywhere (orthographic).
  const double pixel_scale = projection(1, 1) * height / 2.0;
  const std::vector<std::uint32_t>& batch = cache.indices();

  struct Chosen {
    const ObjectSlot* slot;
    int level;
    double depth;
    bool small;
  };
  std::vector<Chosen> chosen;
  chosen.reserve(cache.slots().size());
  for (const ObjectSlot& s : cache.slots()) {
    if (s.index_count == 0 || s.bounds.isEmpty() || (skip && s.node == *skip)) continue;
    const Vector3 centre = s.bounds.center();
    const double radius = s.bounds.diagonal().norm() / 2;
    if (options.frustum_culling) {
      bool outside = false;
      for (const auto& p : planes)
        if (p.head<3>().dot(centre) + p[3] < -radius) {
          outside = true;
          break;
        }
      if (outside) {
        ++out.objects_culled;
        continue;
      }
    }
    const double depth = (centre - eye).dot(forward);
    // The nearest point of the bounding sphere sets the scale (0: the eye is inside).
    const double nearest = depth - radius;
    const double px_per_mm = camera.perspective() ? (nearest > 0 ? pixel_scale / nearest : 0.0) : pixel_scale;
    int level = 0;
    if (options.levels_of_detail && px_per_mm > 0)
      while (level + 1 < s.level_count && s.levels[level + 1].error_mm * px_per_mm <= options.max_error_px) ++level;
    const bool small = px_per_mm > 0 && 2 * radius * px_per_mm < options.per_vertex_lighting_below_px;
    chosen.push_back({&s, level, depth, small});
    ++out.objects_drawn;
  }

  // Opaque per pixel (closed, open), opaque per vertex (closed, open), transparent.
  auto closed = [&](const Chosen& c) { return options.back_face_culling && c.slot->levels[c.level].closed; };
  Viewpoint viewpoint{camera.perspective(), {}, {}};
  for (int k = 0; k < 3; ++k) {
    viewpoint.eye[k] = float(eye[k]);
    viewpoint.forward[k] = float(forward[k]);
  }
  auto gather = [&](DrawRange& range, bool small, bool want_closed) {
    range.first = std::uint32_t(out.indices.size());
    const bool leave_out = want_closed && options.back_faces_left_out;
    for (const Chosen& c : chosen) {
      if (c.slot->transparent || c.small != small || closed(c) != want_closed) continue;
      if (leave_out)
        out.back_faces_left_out += append_facing(out.indices, batch, cache.vertices(), c.slot->levels[c.level], viewpoint);
      else
        append(out.indices, batch, c.slot->levels[c.level]);
    }
    range.count = std::uint32_t(out.indices.size()) - range.first;
  };
  gather(out.closed, false, true);
  gather(out.open, false, false);
  gather(out.small_closed, true, true);
  gather(out.small_open, true, false);
  std::vector<Chosen> transparent;
  for (const Chosen& c : chosen)
    if (c.slot->transparent) transparent.push_back(c);
  std::stable_sort(transparent.begin(), transparent.end(),
                   [](const Chosen& a, const Chosen& b) { return a.depth > b.depth; });
  out.transparent.first = std::uint32_t(out.indices.size());
  for (const Chosen& c : transparent) append(out.indices, batch, c.slot->levels[c.level]);
  out.transparent.count = std::uint32_t(out.indices.size()) - out.transparent.first;
}

}  // namespace ukms::render
