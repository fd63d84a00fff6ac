#pragma once
// The ukms-shell editor (thesis 4.2, issue 8): menu bar, toolbar, 3D work area and
// status bar; File, View, Geometry, Robot menus; the property editor, the pendant
// with its inverse-kinematics dialog, the path panel with the simulation, the GPF
// model wizard and the plugins window. The same code runs in the GLFW window and
// headless (OSMesa with synthetic input). Plugins draw no ImGui: every panel is
// generated from what the registry and the declared properties say.
//
// Frame protocol: ImGui::NewFrame(); editor.build_ui(dt); ImGui::Render();
// editor.render_scene(fb_w, fb_h) (needs the GL context); then the ImGui backend.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gui/document.hpp"
#include "gui/ui_probe.hpp"
#include "render/scene_renderer.hpp"
#include "ukms/math/convention.hpp"
#include "ukms/motion/path_solution.hpp"
#include "ukms/solve/ik_result.hpp"

namespace ukms::gui {

struct EditorOptions {
  /// File holding the recent-files list; empty: not kept (tests).
  std::filesystem::path recent_files_store;
};

/// What the pendant (thesis 4.2.5) shows and edits.
struct PendantState {
  std::string robot;                 ///< robot node name
  std::vector<double> joints;        ///< display units: deg (revolute), mm (prismatic)
  Convention convention = Convention::thesis;
  std::vector<double> pose;          ///< base_T_tool in `convention`, editable
  bool pose_edited = false;          ///< the user typed a pose: stop following FK
  std::optional<IkResult> ik;        ///< the last Inverse result
  std::string ik_solver;             ///< who solved it
  bool show_ik_dialog = false;
  int chosen_solution = -1;          ///< 0-based, in the dialog's order
};

struct SimulationState {
  std::optional<PathSolution> solution;
  std::string error;          ///< why the path could not be resolved
  bool playing = false;
  double time_s = 0.0;
  double speed = 1.0;         ///< playback rate
  std::optional<JointVector> joints_before;  ///< robot joints to restore on Stop
  float shown_progress = 0.0f;  ///< the progress bar's fraction as last drawn
};

class Editor {
 public:
  Editor(Registry& registry, EditorOptions options = {});
  ~Editor();
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  /// Opens a work cell (YAML) or imports a legacy .wld; fits the view.
  Status open(const std::filesystem::path& path);

  /// Builds the whole UI of one frame; dt in seconds (simulation playback).
  void build_ui(double dt);
  /// Draws the 3D work area into the bound framebuffer of fb_width x fb_height
  /// pixels. Initialises the renderer on first use (needs a current context).
  Status render_scene(int fb_width, int fb_height);
  /// True once File > Exit (or the window's close) was confirmed.
  bool exit_requested() const { return exit_confirmed_; }
  /// The window asks to close: goes through the unsaved-changes prompt.
  void request_exit();

  Document& document() { return document_; }
  const UiProbe& probe() const { return probe_; }
  render::Camera& camera() { return camera_; }
  const PendantState& pendant() const { return pendant_; }
  const SimulationState& simulation() const { return simulation_; }
  /// The GPF wizard's live DH table as drawn in the last frame: one row per joint,
  /// cells "joint", "theta (deg)", "d (mm)", "a (mm)", "alpha (deg)" (empty when closed).
  const std::vector<std::vector<std::string>>& wizard_dh_table() const { return gpf_dh_shown_; }
  /// Why the wizard refused the last entry (empty: it took it).
  const std::string& wizard_error() const { return gpf_error_; }
  /// 0: frame selection, 1: lengths and offsets.
  int wizard_step() const { return gpf_step_; }
  const std::string& status_message() const { return status_; }
  /// The selected node's name (empty: none).
  const std::string& selection() const { return selected_; }
  std::optional<NodeId> selected_node() const;
  const std::string& current_path() const { return current_path_; }
  std::vector<std::filesystem::path> recent_files() const { return recent_; }
  render::FrameStats last_frame_stats() const { return stats_; }
  /// Where a world point (mm) appears in the window (logical pixels from the top
  /// left), or nullopt when behind the eye or outside the work area.
  std::optional<ImVec2> screen_position(const Vector3& world) const;

  // Commands shared by the menus, the toolbar and the shortcuts.
  void select(const std::string& node_name);
  void new_cell();
  Status save();
  Status save_as(const std::filesystem::path& path);
  void undo();
  void redo();
  void fit_view();
  void set_view(render::StandardView v);
  Status add_object(const std::string& type_id);
  void delete_selection();
  void open_pendant();
  /// Opens a panel by name: "pendant", "paths", "plugins", "model". False for an
  /// unknown name.
  bool show_panel(std::string_view name);

 private:
  enum class FileAction { none, open, save_as, import_wld, load_plugin };
  enum class Pending { none, new_cell, open, exit };

  // editor_menus.cpp
  void menu_bar();
  void toolbar();
  void status_bar();
  void file_dialog();
  void unsaved_prompt();
  void plugins_window();
  void shortcuts();
  void guard_unsaved(Pending what, std::filesystem::path path = {});
  void perform(Pending what);
  // editor_geometry.cpp
  void scene_panel();
  void property_editor(NodeId node);
  void transform_tools(NodeId node);
  void attachment_editor(NodeId node);
  // editor_robot.cpp
  void pendant_window();
  void ik_dialog();
  void solver_choice(NodeId robot);
  void gpf_wizard();
  void sync_pendant_from_robot(bool force_pose);
  void learn_target();
  void solve_inverse();
  std::optional<NodeId> pendant_robot() const;
  // editor_path.cpp
  void path_window();
  void advance_simulation(double dt);
  void stop_simulation();
  void solve_current_path();
  // editor_view.cpp
  void viewport_input();
  void scene_labels();
  std::optional<NodeId> pick(double x, double y) const;
  void build_overlay();
  void add_grid_for(render::LineBatch& out);

  void set_status(std::string message) { status_ = std::move(message); }
  /// Coalesces the changes of one widget interaction (a drag, typing) into one
  /// undo step: the first change of an interaction calls Document::checkpoint.
  void begin_edit(const std::string& label);
  void remember_recent(const std::filesystem::path& path);
  void load_recent();

  Registry& registry_;
  EditorOptions options_;
  Document document_;
  UiProbe probe_;
  render::SceneRenderer renderer_;
  render::LineBatch overlay_, markers_;
  render::Camera camera_;
  render::FrameStats stats_;
  std::uint64_t seen_generation_ = 0;

  // Work area in ImGui coordinates (logical pixels, top left origin).
  ImVec2 view_min_{0, 0}, view_max_{0, 0};
  ImVec2 display_{1280, 720};
  bool dragging_view_ = false;

  std::string selected_;
  std::string status_ = "Ready";
  std::string current_path_;
  std::vector<std::filesystem::path> recent_;

  bool show_toolbar_ = true, show_status_bar_ = true, show_grid_ = true, show_link_frames_ = false;
  bool show_scene_panel_ = true, show_pendant_ = false, show_paths_ = false, show_plugins_ = false;
  bool show_gpf_wizard_ = false;
  bool edit_open_ = false;

  FileAction file_action_ = FileAction::none;
  std::string file_dialog_path_;
  Pending pending_ = Pending::none;
  std::filesystem::path pending_path_;
  bool show_unsaved_prompt_ = false;
  bool exit_confirmed_ = false;

  PendantState pendant_;
  SimulationState simulation_;
  double translate_step_mm_ = 50.0, rotate_step_deg_ = 15.0;

  // GPF wizard: a robot being modelled, not yet in the scene.
  ObjectPtr gpf_draft_;
  int gpf_step_ = 0;
  std::string gpf_error_;                             // why the last entry was refused
  std::vector<std::vector<std::string>> gpf_dh_shown_;  // the DH table's cells as drawn
};

}  // namespace ukms::gui
