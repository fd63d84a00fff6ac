#include "gui/editor.hpp"

#include <algorithm>
#include <fstream>

#include <imgui.h>

#include "render/gl_api.hpp"
#include "ukms/scene/robot.hpp"
#include "ukms/scene/target_point.hpp"

namespace ukms::gui {

Editor::Editor(Registry& registry, EditorOptions options)
    : registry_(registry), options_(std::move(options)), document_(registry) {
  load_recent();
}

Editor::~Editor() {
  // Plugin-made objects go before the registry that made them (the caller owns
  // the registry and destroys it after the editor).
  gpf_draft_.reset();
}

Status Editor::open(const std::filesystem::path& path) {
  stop_simulation();
  const bool legacy = path.extension() == ".wld";
  if (Status s = document_.open(path, legacy); !s) {
    set_status(s.message());
    return s;
  }
  remember_recent(path);
  selected_.clear();
  current_path_ = document_.cell().paths.empty() ? "" : document_.cell().paths.front().name;
  pendant_ = PendantState{};
  simulation_ = SimulationState{};
  set_status("Opened " + path.string() +
             (document_.warnings().empty() ? "" : " (" + std::to_string(document_.warnings().size()) + " warnings)"));
  renderer_.cache().clear();
  renderer_.sync(document_.cell().scene);
  seen_generation_ = document_.generation();
  if (auto it = render::parse_standard_view(document_.cell().view.view)) camera_.set_view(*it);
  camera_.set_perspective(document_.cell().view.perspective);
  show_grid_ = document_.cell().view.show_grid;
  show_link_frames_ = document_.cell().view.show_link_frames;
  fit_view();
  return Status::ok();
}

std::optional<NodeId> Editor::selected_node() const {
  if (selected_.empty()) return std::nullopt;
  return document_.cell().scene.find(selected_);
}

void Editor::select(const std::string& node_name) {
  selected_ = node_name;
  if (auto n = selected_node(); n && as_robot(document_.cell().scene.object(*n))) {
    if (pendant_.robot != node_name) {
      pendant_.robot = node_name;
      pendant_.ik.reset();
      pendant_.show_ik_dialog = false;
      sync_pendant_from_robot(true);
    }
  }
  if (!node_name.empty()) set_status("Selected " + node_name);
}

void Editor::begin_edit(const std::string& label) {
  if (edit_open_) return;
  document_.checkpoint(label);
  edit_open_ = true;
}

void Editor::new_cell() { guard_unsaved(Pending::new_cell); }

Status Editor::save() {
  if (document_.path().empty()) {
    file_action_ = FileAction::save_as;
    file_dialog_path_ = "untitled.yaml";
    return Error{"choose a file name"};
  }
  return save_as(document_.path());
}

Status Editor::save_as(const std::filesystem::path& path) {
  ViewSettings& v = document_.cell().view;
  v.perspective = camera_.perspective();
  v.show_grid = show_grid_;
  v.show_link_frames = show_link_frames_;
  Status s = document_.save_as(path);
  set_status(s ? "Saved " + path.string() : s.message());
  if (s) remember_recent(path);
  return s;
}

void Editor::undo() {
  const std::string label = document_.undo_label();
  Status s = document_.undo();
  set_status(s ? "Undid " + label : s.message());
}

void Editor::redo() {
  const std::string label = document_.redo_label();
  Status s = document_.redo();
  set_status(s ? "Redid " + label : s.message());
}

void Editor::fit_view() {
  renderer_.sync(document_.cell().scene);
  Eigen::AlignedBox3d b = renderer_.cache().bounds();
  if (b.isEmpty()) b = Eigen::AlignedBox3d(Vector3(-1000, -1000, 0), Vector3(1000, 1000, 1000));
  const double w = std::max(1.0f, view_max_.x - view_min_.x), h = std::max(1.0f, view_max_.y - view_min_.y);
  camera_.fit(b, w > 1 && h > 1 ? w / h : 16.0 / 9.0);
}

void Editor::set_view(render::StandardView v) {
  camera_.set_view(v);
  document_.cell().view.view = std::string(render::to_string(v));
  fit_view();
}

Status Editor::add_object(const std::string& type_id) {
  auto object = registry_.create_object(type_id);
  if (!object) {
    set_status(object.error().message);
    return Error{object.error().message};
  }
  const Registry::ObjectType* type = registry_.object_type(type_id);
  std::string base = type ? type->info.label : type_id;
  std::replace(base.begin(), base.end(), ' ', '_');
  Scene& scene = document_.cell().scene;
  NodeId parent = kRootNode;
  int link = kObjectFrame;
  // A target point belongs to a robot: under its base frame (link 0).
  if (type_id == TargetPoint::kTypeId) {
    if (auto robot = pendant_robot()) {
      parent = *robot;
      link = 0;
      if (auto* tp = dynamic_cast<TargetPoint*>(object->get())) tp->set_robot(scene.name(*robot));
    }
  }
  document_.checkpoint("Add " + base);
  const std::string name = scene.unique_name(base);
  auto node = scene.add(std::move(*object), name, parent, link);
  if (!node) {
    set_status(node.error().message);
    return Error{node.error().message};
  }
  select(name);
  set_status("Added " + name);
  return Status::ok();
}

void Editor::delete_selection() {
  auto node = selected_node();
  if (!node) return;
  stop_simulation();  // before the checkpoint: undo brings back the robot as it was
  document_.checkpoint("Delete " + selected_);
  const std::string name = selected_;
  auto removed = document_.cell().remove_node(*node);
  if (!removed) {
    set_status(removed.error().message);
    return;
  }
  simulation_.solution.reset();
  selected_.clear();
  // The moves and paths that named it go too (a file naming a missing object does
  // not load); say so, since Undo brings them back.
  std::string with;
  auto count = [&with](std::size_t n, const char* what) {
    if (n > 0) with += " and " + std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  count(removed->moves, "move");
  count(removed->paths, "path");
  set_status("Deleted " + name + with + (with.empty() ? "" : " that used it (Undo brings them back)"));
}

void Editor::open_pendant() {
  if (auto robot = pendant_robot()) {
    pendant_.robot = document_.cell().scene.name(*robot);
    sync_pendant_from_robot(true);
    show_pendant_ = true;
  } else {
    set_status("Select a robot first: the pendant drives one robot");
  }
}

bool Editor::show_panel(std::string_view name) {
  if (name == "pendant") open_pendant();
  else if (name == "paths") show_paths_ = true;
  else if (name == "plugins") show_plugins_ = true;
  else if (name == "model") show_gpf_wizard_ = registry_.object_type("robot.gpf") != nullptr;
  else return false;
  return true;
}

void Editor::build_ui(double dt) {
  probe_.next_frame();
  if (seen_generation_ != document_.generation()) {
    // The cell object was replaced (undo, redo, new, open): node ids and objects are
    // new; the selection and the pendant keep their names.
    seen_generation_ = document_.generation();
    renderer_.cache().clear();
    if (!selected_node()) selected_.clear();
    sync_pendant_from_robot(true);
    simulation_.solution.reset();
  }
  if (!ImGui::IsAnyItemActive()) edit_open_ = false;

  const ImGuiIO& io = ImGui::GetIO();
  display_ = io.DisplaySize;
  shortcuts();
  menu_bar();
  float top = ImGui::GetFrameHeight();
  if (show_toolbar_) {
    toolbar();
    top += 38.0f;
  }
  float bottom = display_.y;
  if (show_status_bar_) {
    status_bar();
    bottom -= ImGui::GetFrameHeight() + 6.0f;
  }
  float left = 0.0f;
  if (show_scene_panel_) {
    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(310, bottom - top));
    scene_panel();
    left = 310.0f;
  }
  view_min_ = ImVec2(left, top);
  view_max_ = ImVec2(display_.x, bottom);

  if (show_pendant_) pendant_window();
  if (pendant_.show_ik_dialog) ik_dialog();
  if (show_paths_) path_window();
  if (show_plugins_) plugins_window();
  if (show_gpf_wizard_) gpf_wizard();
  else gpf_dh_shown_.clear();
  file_dialog();
  unsaved_prompt();

  advance_simulation(dt);
  viewport_input();
  scene_labels();
}

Status Editor::render_scene(int fb_width, int fb_height) {
  if (!renderer_.initialised())
    if (Status s = renderer_.init(); !s) return s;
  const ImGuiIO& io = ImGui::GetIO();
  const float sx = io.DisplaySize.x > 0 ? fb_width / io.DisplaySize.x : 1.0f;
  const float sy = io.DisplaySize.y > 0 ? fb_height / io.DisplaySize.y : 1.0f;
  glViewport(0, 0, fb_width, fb_height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.12f, 0.13f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  render::FrameSettings frame;
  frame.x = int(view_min_.x * sx);
  frame.width = std::max(1, int((view_max_.x - view_min_.x) * sx));
  frame.height = std::max(1, int((view_max_.y - view_min_.y) * sy));
  frame.y = fb_height - int(view_max_.y * sy);  // GL counts from the bottom
  frame.camera = camera_;
  frame.selected = selected_node();
  build_overlay();
  frame.overlay = &overlay_;
  frame.markers = &markers_;
  stats_ = renderer_.draw(document_.cell().scene, frame);
  glViewport(0, 0, fb_width, fb_height);
  return Status::ok();
}

void Editor::remember_recent(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec);
  recent_.erase(std::remove(recent_.begin(), recent_.end(), p), recent_.end());
  recent_.insert(recent_.begin(), p);
  if (recent_.size() > 8) recent_.resize(8);
  if (options_.recent_files_store.empty()) return;
  std::filesystem::create_directories(options_.recent_files_store.parent_path(), ec);
  std::ofstream out(options_.recent_files_store);
  for (const auto& r : recent_) out << r.string() << "\n";
}

void Editor::load_recent() {
  if (options_.recent_files_store.empty()) return;
  std::ifstream in(options_.recent_files_store);
  std::string line;
  while (std::getline(in, line) && recent_.size() < 8)
    if (!line.empty()) recent_.emplace_back(line);
}

}  // namespace ukms::gui
