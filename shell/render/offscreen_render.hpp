#pragma once
// One picture of a work cell, headless: what `ukms render` and the pixel tests use.

#include "render/camera.hpp"
#include "render/image.hpp"
#include "ukms/io/work_cell.hpp"

namespace ukms::render {

struct PictureRequest {
  int width = 1280, height = 720;
  StandardView view = StandardView::iso;
  bool perspective = true;
  bool grid = true;
  bool link_frames = false;
  bool target_frames = true;
  bool paths = true;
};

/// The camera of a standard view that frames `bounds` at this size.
Camera framing_camera(const Eigen::AlignedBox3d& bounds, StandardView view, bool perspective, int width,
                      int height);

/// Renders the cell into a new OSMesa context. Errors: context creation, GL version.
Expected<Image> render_picture(const WorkCell& cell, const PictureRequest& request);

}  // namespace ukms::render
