// The 3D work area: orbit (left drag), pan (right or middle drag, or Shift+left),
// zoom (wheel), pick (left click), keys F (fit) and +/-; target labels; the overlay
// (grid and axes, link frames, target frames, paths, finding markers).
#include <cmath>

#include <imgui.h>

#include "gui/editor.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/scene/robot.hpp"
#include "ukms/scene/target_point.hpp"

namespace ukms::gui {

std::optional<ImVec2> Editor::screen_position(const Vector3& world) const {
  const int w = int(view_max_.x - view_min_.x), h = int(view_max_.y - view_min_.y);
  auto p = camera_.project(world, w, h);
  if (!p || p->x() < 0 || p->y() < 0 || p->x() >= w || p->y() >= h) return std::nullopt;
  return ImVec2(view_min_.x + float(p->x()), view_min_.y + float(p->y()));
}

std::optional<NodeId> Editor::pick(double x, double y) const {
  const int w = int(view_max_.x - view_min_.x), h = int(view_max_.y - view_min_.y);
  if (w <= 0 || h <= 0) return std::nullopt;
  const double px = x - view_min_.x, py = y - view_min_.y;
  const Scene& scene = document_.cell().scene;
  // Target points are thin: a click within 8 pixels of one picks it first.
  std::optional<NodeId> best;
  double best_d2 = 64.0;
  for (NodeId n : scene.preorder()) {
    if (scene.object(n).type_id() != TargetPoint::kTypeId || !scene.object(n).visible()) continue;
    if (auto p = camera_.project(scene.world_T_node(n).translation(), w, h)) {
      const double d2 = (p->x() - px) * (p->x() - px) + (p->y() - py) * (p->y() - py);
      if (d2 < best_d2) {
        best_d2 = d2;
        best = n;
      }
    }
  }
  if (best) return best;
  if (auto hit = renderer_.cache().pick(camera_.ray_through(px, py, w, h))) return hit->node;
  return std::nullopt;
}

void Editor::viewport_input() {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const bool inside = m.x >= view_min_.x && m.x < view_max_.x && m.y >= view_min_.y && m.y < view_max_.y;
  const float h = std::max(1.0f, view_max_.y - view_min_.y);
  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false)) delete_selection();
    if (ImGui::IsKeyPressed('F', false) && !io.KeyCtrl) fit_view();
  }
  if (dragging_view_) {
    const ImVec2 d = io.MouseDelta;
    const bool pan = io.MouseDown[1] || io.MouseDown[2] || (io.MouseDown[0] && io.KeyShift);
    if (pan) camera_.pan(-d.x / h, d.y / h);
    else if (io.MouseDown[0]) camera_.orbit(-d.x * 0.008, d.y * 0.008);
    if (!io.MouseDown[0] && !io.MouseDown[1] && !io.MouseDown[2]) dragging_view_ = false;
    return;
  }
  if (io.WantCaptureMouse || !inside) return;
  if (io.MouseWheel != 0) camera_.zoom(std::pow(1.15, io.MouseWheel));
  for (int b = 0; b < 3; ++b)
    if (ImGui::IsMouseDragging(b, 4.0f)) dragging_view_ = true;
  if (ImGui::IsMouseReleased(0) && !dragging_view_) {
    if (auto n = pick(m.x, m.y)) {
      select(document_.cell().scene.name(*n));
      if (ImGui::IsMouseDoubleClicked(0)) show_scene_panel_ = true;
    } else {
      selected_.clear();
      set_status("Ready");
    }
  }
}

void Editor::scene_labels() {
  const int w = int(view_max_.x - view_min_.x), h = int(view_max_.y - view_min_.y);
  if (w <= 0 || h <= 0) return;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const Scene& scene = document_.cell().scene;
  draw->PushClipRect(view_min_, view_max_);
  for (NodeId n : scene.preorder()) {
    const Object3D& o = scene.object(n);
    if (o.type_id() != TargetPoint::kTypeId || !o.visible()) continue;
    if (auto p = camera_.project(scene.world_T_node(n).translation(), w, h)) {
      const ImVec2 at(view_min_.x + float(p->x()) + 6, view_min_.y + float(p->y()) - 16);
      const bool sel = scene.name(n) == selected_;
      draw->AddText(at, sel ? IM_COL32(255, 170, 40, 255) : IM_COL32(240, 240, 240, 230), scene.name(n).c_str());
    }
  }
  draw->PopClipRect();
}

void Editor::build_overlay() {
  overlay_.clear();
  markers_.clear();
  const WorkCell& cell = document_.cell();
  if (show_grid_) add_grid_for(overlay_);
  if (show_link_frames_) render::add_link_frames(markers_, cell.scene, 150);
  render::add_target_frames(markers_, cell.scene, 80);
  render::add_paths(markers_, cell, current_path_);
  if (!simulation_.solution) return;
  // Findings marked where they are on the path: between the previous target (or
  // the start) and the segment's target, at the finding's fraction.
  const PathSolution& s = *simulation_.solution;
  auto robot_node = cell.scene.find(s.robot_name);
  const Robot* robot = robot_node ? as_robot(cell.scene.object(*robot_node)) : nullptr;
  if (!robot || s.start_joints.size() != robot->dof()) return;
  const Pose world_T_base = cell.scene.world_T_node(*robot_node) * robot->chain().mount_T_base();
  auto target_point = [&](int segment) -> Vector3 {
    if (segment < 0) return world_T_base * forward_kinematics(robot->chain(), s.start_joints).translation();
    return world_T_base * s.targets[std::size_t(segment)].base_T_target.translation();
  };
  for (const Finding& f : s.findings) {
    if (f.segment < 0 || f.segment >= int(s.targets.size())) continue;
    const Vector3 a = target_point(f.segment - 1), b = target_point(f.segment);
    const Colour c = f.severity == Severity::error     ? Colour{1.0f, 0.15f, 0.1f, 1}
                     : f.severity == Severity::warning ? Colour{1.0f, 0.75f, 0.1f, 1}
                                                       : Colour{0.5f, 0.7f, 1.0f, 1};
    markers_.add_cross(a + (b - a) * f.fraction, 60, c);
  }
}

void Editor::add_grid_for(render::LineBatch& out) {
  render::add_grid(out, render::grid_spacing_for(renderer_.cache().bounds()), 10);
}

}  // namespace ukms::gui
