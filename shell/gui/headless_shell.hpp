#pragma once
// The shell without a window: an OSMesa context, the same UiContext and Editor as
// ukms-shell, and synthetic mouse and keyboard input through ImGui 1.86's io
// fields. Tests drive it like a user: click the widget named "pendant.inverse",
// type into "pendant.pose.0", read the pixels.

#include <memory>
#include <string>

#include "gui/ui_context.hpp"
#include "render/image.hpp"
#include "render/osmesa_context.hpp"

namespace ukms::gui {

class HeadlessShell {
 public:
  /// A width x height pixel shell; the registry must outlive it.
  static Expected<std::unique_ptr<HeadlessShell>> create(Registry& registry, int width, int height,
                                                         EditorOptions options = {});
  ~HeadlessShell();

  Editor& editor() { return *editor_; }

  /// Runs frames with the current input (1/60 s each).
  Status frames(int n = 1);
  /// Moves the mouse over the widget, presses and releases the left button, then
  /// lets the UI settle. The error names the widget when the last frames did not show it.
  Status click(const std::string& widget);
  /// Clicks at a point of the window (logical pixels from the top left).
  Status click_at(float x, float y);
  /// Clicks into a text or number field, selects all, types `text`, presses Enter.
  Status type_into(const std::string& widget, const std::string& text);
  /// Presses a key (ImGuiKey_*) with optional Ctrl for one frame.
  Status press_key(int imgui_key, bool ctrl = false);

  /// The last frame's pixels.
  render::Image capture() const;

 private:
  HeadlessShell() = default;
  std::unique_ptr<render::OsmesaContext> gl_;
  std::unique_ptr<UiContext> ui_;
  std::unique_ptr<Editor> editor_;
  int width_ = 0, height_ = 0;
};

}  // namespace ukms::gui
