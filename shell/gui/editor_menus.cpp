// Menu bar, toolbar, status bar, file dialogs, the unsaved-changes prompt and the
// plugins window (thesis 4.2.1 to 4.2.3).
#include <algorithm>
#include <map>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui/editor.hpp"
#include "gui/icons.hpp"
#include "ukms/scene/robot.hpp"

namespace ukms::gui {

void Editor::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || !io.KeyCtrl) return;
  // ImGui 1.86 names only a few letter keys; the others are GLFW's key codes, which
  // are their ASCII capitals.
  auto pressed = [](int key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false); };
  auto letter = [](char c) { return ImGui::IsKeyPressed(c, false); };
  if (pressed(ImGuiKey_Z)) io.KeyShift ? redo() : undo();
  if (pressed(ImGuiKey_Y)) redo();
  if (letter('S')) (void)save();
  if (letter('N')) new_cell();
  if (letter('O')) {
    file_action_ = FileAction::open;
    file_dialog_path_ = document_.path().empty() ? "" : document_.path().parent_path().string() + "/";
  }
}

void Editor::menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  const bool file_open = ImGui::BeginMenu("File");
  probe_.record("menu.file");
  if (file_open) {
    if (ImGui::MenuItem("New", "Ctrl+N")) new_cell();
    if (ImGui::MenuItem("Open...", "Ctrl+O")) {
      file_action_ = FileAction::open;
      file_dialog_path_ = document_.path().empty() ? "" : document_.path().parent_path().string() + "/";
    }
    if (ImGui::BeginMenu("Open Recent", !recent_.empty())) {
      for (const auto& r : recent_)
        if (ImGui::MenuItem(r.string().c_str())) guard_unsaved(Pending::open, r);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) (void)save();
    probe_.record("menu.file.save");
    if (ImGui::MenuItem("Save As...")) {
      file_action_ = FileAction::save_as;
      file_dialog_path_ = document_.path().empty() ? "untitled.yaml" : document_.path().string();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Import legacy .wld...")) {
      file_action_ = FileAction::import_wld;
      file_dialog_path_.clear();
    }
    if (ImGui::MenuItem("Load plugin...")) {
      file_action_ = FileAction::load_plugin;
      file_dialog_path_.clear();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Exit")) request_exit();
    ImGui::EndMenu();
  }

  const bool edit_open = ImGui::BeginMenu("Edit");
  probe_.record("menu.edit");
  if (edit_open) {
    const std::string undo_text = "Undo " + document_.undo_label();
    const std::string redo_text = "Redo " + document_.redo_label();
    if (ImGui::MenuItem(undo_text.c_str(), "Ctrl+Z", false, document_.can_undo())) undo();
    probe_.record("menu.edit.undo");
    if (ImGui::MenuItem(redo_text.c_str(), "Ctrl+Y", false, document_.can_redo())) redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Delete", "Del", false, selected_node().has_value())) delete_selection();
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("ISO view")) set_view(render::StandardView::iso);
    if (ImGui::MenuItem("Front view (XZ)")) set_view(render::StandardView::front);
    if (ImGui::MenuItem("Side view (YZ)")) set_view(render::StandardView::side);
    if (ImGui::MenuItem("Top view (XY)")) set_view(render::StandardView::top);
    ImGui::Separator();
    if (ImGui::MenuItem("Zoom in", "+")) camera_.zoom(1.25);
    if (ImGui::MenuItem("Zoom out", "-")) camera_.zoom(0.8);
    if (ImGui::MenuItem("Fit", "F")) fit_view();
    ImGui::Separator();
    bool perspective = camera_.perspective();
    if (ImGui::MenuItem("Perspective projection", nullptr, &perspective)) camera_.set_perspective(perspective);
    ImGui::MenuItem("Grid and axes", nullptr, &show_grid_);
    ImGui::MenuItem("Link frames", nullptr, &show_link_frames_);
    ImGui::Separator();
    ImGui::MenuItem("Toolbar", nullptr, &show_toolbar_);
    ImGui::MenuItem("Status bar", nullptr, &show_status_bar_);
    ImGui::MenuItem("Scene panel", nullptr, &show_scene_panel_);
    ImGui::EndMenu();
  }

  // Every object type the loaded plugins register, grouped by their category: a
  // third-party type appears here with no shell change.
  const bool geometry_open = ImGui::BeginMenu("Geometry");
  probe_.record("menu.geometry");
  if (geometry_open) {
    std::map<std::string, std::vector<const Registry::ObjectType*>> by_category;
    for (const Registry::ObjectType* t : registry_.object_types())
      by_category[t->info.category.empty() ? "Other" : t->info.category].push_back(t);
    auto item = [&](const Registry::ObjectType* t) {
      const std::string label = t->info.label.empty() ? t->info.type_id : t->info.label;
      if (ImGui::MenuItem(label.c_str())) (void)add_object(t->info.type_id);
      probe_.record("menu.geometry." + t->info.type_id);
      if (ImGui::IsItemHovered() && !t->info.description.empty())
        ImGui::SetTooltip("%s (%s, from %s)", t->info.description.c_str(), t->info.type_id.c_str(),
                          t->plugin_id.c_str());
    };
    if (auto it = by_category.find("Geometry"); it != by_category.end())
      for (const auto* t : it->second) item(t);
    for (const auto& [category, types] : by_category) {
      if (category == "Geometry") continue;
      if (ImGui::BeginMenu(category.c_str())) {
        for (const auto* t : types) item(t);
        ImGui::EndMenu();
      }
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Delete selected", "Del", false, selected_node().has_value())) delete_selection();
    ImGui::EndMenu();
  }

  const bool robot_open = ImGui::BeginMenu("Robot");
  probe_.record("menu.robot");
  if (robot_open) {
    const bool has_gpf = registry_.object_type("robot.gpf") != nullptr;
    if (ImGui::MenuItem("Model...", nullptr, false, has_gpf)) {
      show_gpf_wizard_ = true;
      gpf_step_ = 0;
      gpf_draft_.reset();
      gpf_error_.clear();
    }
    probe_.record("menu.robot.model");
    if (!has_gpf && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("the robot.gpf object type is not loaded (see Plugins)");
    if (ImGui::MenuItem("Pendant View", nullptr, show_pendant_)) open_pendant();
    probe_.record("menu.robot.pendant");
    if (ImGui::MenuItem("Path and Simulation", nullptr, show_paths_)) show_paths_ = !show_paths_;
    probe_.record("menu.robot.paths");
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("Plugins")) {
    if (ImGui::MenuItem("Plugins window", nullptr, show_plugins_)) show_plugins_ = !show_plugins_;
    if (ImGui::MenuItem("Load plugin...")) {
      file_action_ = FileAction::load_plugin;
      file_dialog_path_.clear();
    }
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void Editor::toolbar() {
  ImGui::SetNextWindowPos(ImVec2(0, ImGui::GetFrameHeight()));
  ImGui::SetNextWindowSize(ImVec2(display_.x, 38));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 4));
  ImGui::Begin("##toolbar", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollbar);
  auto button = [&](const char* id, Icon icon, const char* tip, bool enabled = true) {
    const bool clicked = icon_button(id, icon, tip, enabled);
    probe_.record(std::string("toolbar.") + id);
    ImGui::SameLine();
    return clicked;
  };
  if (button("new", Icon::new_file, "New work cell (Ctrl+N)")) new_cell();
  if (button("open", Icon::open, "Open... (Ctrl+O)")) file_action_ = FileAction::open;
  if (button("save", Icon::save, "Save (Ctrl+S)")) (void)save();
  ImGui::SameLine(0, 14);
  if (button("undo", Icon::undo, "Undo (Ctrl+Z)", document_.can_undo())) undo();
  if (button("redo", Icon::redo, "Redo (Ctrl+Y)", document_.can_redo())) redo();
  ImGui::SameLine(0, 14);
  if (button("iso", Icon::view_iso, "ISO view")) set_view(render::StandardView::iso);
  if (button("front", Icon::view_front, "Front view (XZ)")) set_view(render::StandardView::front);
  if (button("side", Icon::view_side, "Side view (YZ)")) set_view(render::StandardView::side);
  if (button("top", Icon::view_top, "Top view (XY)")) set_view(render::StandardView::top);
  if (button("zoom_in", Icon::zoom_in, "Zoom in")) camera_.zoom(1.25);
  if (button("zoom_out", Icon::zoom_out, "Zoom out")) camera_.zoom(0.8);
  if (button("fit", Icon::fit, "Fit the cell in the view")) fit_view();
  ImGui::SameLine(0, 14);
  if (button("cube", Icon::cube, "Add a cube", registry_.object_type("cube") != nullptr)) (void)add_object("cube");
  if (button("delete", Icon::remove, "Delete the selection", selected_node().has_value())) delete_selection();
  ImGui::SameLine(0, 14);
  if (button("model", Icon::robot, "Robot model (GPF wizard)", registry_.object_type("robot.gpf") != nullptr)) {
    show_gpf_wizard_ = true;
    gpf_step_ = 0;
    gpf_draft_.reset();
  }
  if (button("pendant", Icon::pendant, "Pendant view")) open_pendant();
  if (button("simulate", Icon::play, "Path and simulation")) {
    show_paths_ = true;
    solve_current_path();
    simulation_.playing = simulation_.solution.has_value();
  }
  if (button("plugins", Icon::plugin, "Plugins")) show_plugins_ = !show_plugins_;
  ImGui::End();
  ImGui::PopStyleVar();
}

void Editor::status_bar() {
  const float h = ImGui::GetFrameHeight() + 6.0f;
  ImGui::SetNextWindowPos(ImVec2(0, display_.y - h));
  ImGui::SetNextWindowSize(ImVec2(display_.x, h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 3));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  // Five columns (thesis 4.2.1): message, selected object, origin X, Y, Z.
  if (ImGui::BeginTable("##status_columns", 5, ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("message", ImGuiTableColumnFlags_WidthStretch);
    for (const char* c : {"name", "x", "y", "z"})
      ImGui::TableSetupColumn(c, ImGuiTableColumnFlags_WidthFixed, c[1] ? 200.0f : 110.0f);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted((status_ + (document_.modified() ? "   [modified]" : "")).c_str());
    if (auto n = selected_node()) {
      const PoseValue o = document_.cell().scene.object(*n).origin_value();
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(selected_.c_str());
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("X %.1f", o.x);
      ImGui::TableSetColumnIndex(3);
      ImGui::Text("Y %.1f", o.y);
      ImGui::TableSetColumnIndex(4);
      ImGui::Text("Z %.1f", o.z);
    }
    ImGui::EndTable();
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void Editor::file_dialog() {
  if (file_action_ == FileAction::none) return;
  const char* title = file_action_ == FileAction::open       ? "Open work cell"
                      : file_action_ == FileAction::save_as  ? "Save work cell as"
                      : file_action_ == FileAction::import_wld ? "Import legacy .wld"
                                                               : "Load plugin";
  ImGui::OpenPopup(title);
  ImGui::SetNextWindowSize(ImVec2(620, 420), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
  ImGui::SetNextItemWidth(-1);
  const bool enter = ImGui::InputText("##path", &file_dialog_path_, ImGuiInputTextFlags_EnterReturnsTrue);
  probe_.record("file_dialog.path");
  // A listing of the folder typed so far, filtered by the extensions that fit.
  namespace fs = std::filesystem;
  fs::path dir = file_dialog_path_.empty() ? fs::current_path() : fs::path(file_dialog_path_);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) dir = dir.parent_path();
  if (dir.empty()) dir = fs::current_path(ec);
  ImGui::BeginChild("##listing", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() - 4), true);
  if (ImGui::Selectable("..")) file_dialog_path_ = dir.parent_path().string() + "/";
  std::vector<fs::directory_entry> entries;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    entries.push_back(*it);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
  for (const auto& e : entries) {
    const std::string ext = e.path().extension().string();
    const bool folder = e.is_directory(ec);
    const bool fits = folder || (file_action_ == FileAction::load_plugin ? ext == ".so"
                                 : file_action_ == FileAction::import_wld ? ext == ".wld"
                                                                          : ext == ".yaml" || ext == ".yml");
    if (!fits) continue;
    const std::string label = e.path().filename().string() + (folder ? "/" : "");
    if (ImGui::Selectable(label.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick))
      file_dialog_path_ = e.path().string() + (folder ? "/" : "");
  }
  ImGui::EndChild();
  const bool ok = ImGui::Button("OK", ImVec2(90, 0)) || enter;
  probe_.record("file_dialog.ok");
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel", ImVec2(90, 0));
  if (ok && !file_dialog_path_.empty()) {
    const fs::path p = file_dialog_path_;
    const FileAction action = file_action_;
    file_action_ = FileAction::none;
    ImGui::CloseCurrentPopup();
    switch (action) {
      case FileAction::open:
      case FileAction::import_wld: guard_unsaved(Pending::open, p); break;
      case FileAction::save_as: (void)save_as(p); break;
      case FileAction::load_plugin: {
        const PluginRecord& r = registry_.load(p);
        set_status(r.state == PluginState::loaded
                       ? "Loaded plugin " + r.id + " " + r.version
                       : "Plugin " + p.string() + " " + std::string(to_string(r.state)) + ": " + r.reason);
        show_plugins_ = true;
        break;
      }
      case FileAction::none: break;
    }
  } else if (cancel) {
    file_action_ = FileAction::none;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void Editor::request_exit() { guard_unsaved(Pending::exit); }

void Editor::guard_unsaved(Pending what, std::filesystem::path path) {
  pending_path_ = std::move(path);
  if (document_.modified()) {
    pending_ = what;
    show_unsaved_prompt_ = true;
  } else {
    perform(what);
  }
}

void Editor::perform(Pending what) {
  switch (what) {
    case Pending::new_cell:
      stop_simulation();
      document_.reset();
      selected_.clear();
      current_path_.clear();
      pendant_ = PendantState{};
      show_pendant_ = false;
      set_status("New work cell");
      break;
    case Pending::open: (void)open(pending_path_); break;
    case Pending::exit: exit_confirmed_ = true; break;
    case Pending::none: break;
  }
  pending_ = Pending::none;
}

void Editor::unsaved_prompt() {
  if (!show_unsaved_prompt_) return;
  ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const std::string name = document_.path().empty() ? "the new cell" : document_.path().filename().string();
  ImGui::Text("Save the changes to %s first?", name.c_str());
  const bool save_clicked = ImGui::Button("Save", ImVec2(100, 0));
  probe_.record("unsaved.save");
  ImGui::SameLine();
  const bool discard = ImGui::Button("Discard", ImVec2(100, 0));
  probe_.record("unsaved.discard");
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel", ImVec2(100, 0));
  probe_.record("unsaved.cancel");
  if (save_clicked || discard || cancel) {
    show_unsaved_prompt_ = false;
    ImGui::CloseCurrentPopup();
    const Pending what = pending_;
    pending_ = Pending::none;
    if (save_clicked) {
      if (save()) perform(what);
    } else if (discard) {
      perform(what);
    }
  }
  ImGui::EndPopup();
}

void Editor::plugins_window() {
  ImGui::SetNextWindowSize(ImVec2(980, 440), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Plugins", &show_plugins_)) {
    ImGui::End();
    return;
  }
  probe_.record_window("plugins.window");
  if (ImGui::BeginTable("##plugins", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_Resizable)) {
    // The reason is the long text a user reads when a plugin does not load: the widest.
    ImGui::TableSetupColumn("Plugin", ImGuiTableColumnFlags_WidthStretch, 1.2f);
    ImGui::TableSetupColumn("State", ImGuiTableColumnFlags_WidthStretch, 0.6f);
    ImGui::TableSetupColumn("Provides", ImGuiTableColumnFlags_WidthStretch, 1.2f);
    ImGui::TableSetupColumn("Reason", ImGuiTableColumnFlags_WidthStretch, 3.0f);
    ImGui::TableSetupColumn("File", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableHeadersRow();
    for (const PluginRecord& r : registry_.plugins()) {
      // One row per file (or per built-in registration), named by it for tests.
      const std::string row = "plugins." + (r.path.empty() ? r.id : r.path.filename().string());
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      if (r.id.empty())
        ImGui::TextDisabled("(no id)");  // a file rejected before it could say who it is
      else
        ImGui::Text("%s %s", r.id.c_str(), r.version.c_str());
      ImGui::TableSetColumnIndex(1);
      const ImVec4 colour = r.state == PluginState::loaded ? ImVec4(0.4f, 0.9f, 0.4f, 1) : ImVec4(1, 0.5f, 0.3f, 1);
      ImGui::TextColored(colour, "%s", std::string(to_string(r.state)).c_str());
      probe_.record(row + ".state");
      ImGui::TableSetColumnIndex(2);
      std::string provides;
      for (const auto* list : {&r.object_types, &r.solvers, &r.exporters})
        for (const auto& id : *list) provides += (provides.empty() ? "" : ", ") + id;
      ImGui::TextWrapped("%s", provides.c_str());
      ImGui::TableSetColumnIndex(3);
      ImGui::TextWrapped("%s", r.reason.c_str());
      probe_.record(row + ".reason");
      ImGui::TableSetColumnIndex(4);
      ImGui::TextUnformatted(r.path.empty() ? "(built in)" : r.path.filename().string().c_str());
      if (ImGui::IsItemHovered() && !r.path.empty()) ImGui::SetTooltip("%s", r.path.string().c_str());
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace ukms::gui
