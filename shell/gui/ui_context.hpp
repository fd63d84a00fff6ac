#pragma once
// The ImGui context of the shell and its OpenGL 3 backend, the same for the GLFW
// window and the headless OSMesa context. A platform layer (GLFW, or the headless
// driver's synthetic input) fills ImGuiIO's display size, time and input.

#include "gui/editor.hpp"

namespace ukms::gui {

class UiContext {
 public:
  /// Creates the ImGui context (no imgui.ini, no log), the style and the font, and
  /// initialises the OpenGL 3 backend with "#version 330 core". Needs a current GL
  /// 3.3 context; the error says so otherwise.
  static Expected<std::unique_ptr<UiContext>> create();
  ~UiContext();
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;

  /// One frame of the editor: backend NewFrame, ImGui::NewFrame, the editor's UI,
  /// the 3D view and the UI on top. The display size, time step and input must be
  /// set in ImGuiIO before (by the platform layer). fb_* are framebuffer pixels.
  Status frame(Editor& editor, int fb_width, int fb_height);

 private:
  UiContext() = default;
  ImGuiContext* context_ = nullptr;
  bool backend_ = false;
};

}  // namespace ukms::gui
