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

}  // namespace

void build_draw_list(const GeometryCache& cache, const Camera& camera, double aspect, int height,
                     const DrawOptions& options, std::optional<NodeId> skip, DrawList& out) {
  out.indices.clear();
  out.closed_count = out.open_count = out.transparent_count = 0;
  out.objects_drawn = out.objects_culled = 0;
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
    int level = 0;
    if (options.levels_of_detail && s.level_count > 1) {
      // The nearest point of the bounding sphere sets the scale.
      const double nearest = depth - radius;
      const double px_per_mm = camera.perspective() ? (nearest > 0 ? pixel_scale / nearest : 0.0) : pixel_scale;
      if (px_per_mm > 0)
        while (level + 1 < s.level_count && s.levels[level + 1].error_mm * px_per_mm <= options.max_error_px) ++level;
    }
    chosen.push_back({&s, level, depth});
    ++out.objects_drawn;
  }

  // Closed opaque first, then open opaque, then transparent far to near.
  auto closed = [&](const Chosen& c) { return options.back_face_culling && c.slot->levels[c.level].closed; };
  for (const Chosen& c : chosen)
    if (!c.slot->transparent && closed(c)) append(out.indices, batch, c.slot->levels[c.level]);
  out.closed_count = std::uint32_t(out.indices.size());
  for (const Chosen& c : chosen)
    if (!c.slot->transparent && !closed(c)) append(out.indices, batch, c.slot->levels[c.level]);
  out.open_count = std::uint32_t(out.indices.size()) - out.closed_count;
  std::vector<Chosen> transparent;
  for (const Chosen& c : chosen)
    if (c.slot->transparent) transparent.push_back(c);
  std::stable_sort(transparent.begin(), transparent.end(),
                   [](const Chosen& a, const Chosen& b) { return a.depth > b.depth; });
  for (const Chosen& c : transparent) append(out.indices, batch, c.slot->levels[c.level]);
  out.transparent_count = std::uint32_t(out.indices.size()) - out.closed_count - out.open_count;
}

}  // namespace ukms::render
