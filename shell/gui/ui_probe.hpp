#pragma once
// Where the named widgets of the last frame were, so that the headless driver (and
// tests) can click the Inverse button like a user does instead of calling code
// behind the UI. Ids are stable strings: "pendant.inverse", "menu.robot", ...

#include <map>
#include <optional>
#include <string>

#include <imgui.h>

namespace ukms::gui {

struct WidgetRect {
  ImVec2 min, max;
  int frame = 0;  ///< frame in which the widget was last submitted
  ImVec2 centre() const { return {(min.x + max.x) / 2, (min.y + max.y) / 2}; }
};

class UiProbe {
 public:
  void next_frame() { ++frame_; }
  /// Records the last submitted ImGui item under `id`.
  void record(const std::string& id) {
    rects_[id] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), frame_};
  }
  /// Records the current window under `id` (where its rows can be seen).
  void record_window(const std::string& id) {
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rects_[id] = {at, ImVec2(at.x + size.x, at.y + size.y), frame_};
  }
  /// The rectangle if the widget was submitted in the current or previous frame.
  std::optional<WidgetRect> find(const std::string& id) const {
    auto it = rects_.find(id);
    if (it == rects_.end() || it->second.frame + 1 < frame_) return std::nullopt;
    return it->second;
  }
  int frame() const { return frame_; }

 private:
  std::map<std::string, WidgetRect> rects_;
  int frame_ = 0;
};

}  // namespace ukms::gui
