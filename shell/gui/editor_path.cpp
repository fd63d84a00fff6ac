// The path panel (thesis 4.2.6, 5.3.4): the targets of a path, reordered, renamed,
// deleted, with move type, via point, speed and zone; the simulation with play,
// pause, step, speed and progress; the path module's findings, listed here and
// marked in the view.
#include <algorithm>
#include <cmath>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui/editor.hpp"
#include "ukms/io/cell_path.hpp"
#include "ukms/scene/robot.hpp"
#include "ukms/scene/target_point.hpp"

namespace ukms::gui {
namespace {

// The target points a circular move can pass through: every one but its own target.
std::vector<std::string> via_candidates(const Scene& scene, const std::string& target) {
  std::vector<std::string> names;
  for (NodeId n : scene.preorder())
    if (scene.object(n).type_id() == TargetPoint::kTypeId && scene.name(n) != target) names.push_back(scene.name(n));
  return names;
}

// A move made circular gets a via point at once (a circular move without one cannot
// be saved or solved): the first target point that is neither its start nor its end.
// Empty when the cell has no such point.
std::string first_via(const Scene& scene, const Path& path, std::size_t move) {
  const std::string& start = move > 0 ? path.moves[move - 1].target : std::string();
  for (const std::string& name : via_candidates(scene, path.moves[move].target))
    if (name != start) return name;
  return {};
}

}  // namespace

void Editor::solve_current_path() {
  simulation_.solution.reset();
  simulation_.error.clear();
  const Path* path = document_.cell().find_path(current_path_);
  if (!path && !document_.cell().paths.empty()) {
    current_path_ = document_.cell().paths.front().name;
    path = &document_.cell().paths.front();
  }
  if (!path) {
    simulation_.error = "no path: teach targets with the pendant's Learn TP";
    return;
  }
  auto solved = solve_path(document_.cell(), *path, registry_);
  if (!solved) {
    simulation_.error = solved.error().message;
    set_status(simulation_.error);
    return;
  }
  simulation_.solution = std::move(*solved);
  simulation_.time_s = 0.0;
}

void Editor::stop_simulation() {
  if (simulation_.joints_before) {
    if (auto node = document_.cell().scene.find(simulation_.solution ? simulation_.solution->robot_name : ""))
      if (Robot* robot = as_robot(document_.cell().scene.object(*node)))
        (void)robot->set_joints(*simulation_.joints_before);
  }
  simulation_.joints_before.reset();
  simulation_.playing = false;
  simulation_.time_s = 0.0;
}

void Editor::advance_simulation(double dt) {
  if (!simulation_.solution) {
    simulation_.playing = false;
    return;
  }
  const PathSolution& sol = *simulation_.solution;
  auto node = document_.cell().scene.find(sol.robot_name);
  Robot* robot = node ? as_robot(document_.cell().scene.object(*node)) : nullptr;
  if (!robot) return;
  if (simulation_.playing) {
    if (!simulation_.joints_before) simulation_.joints_before = robot->joints();
    simulation_.time_s += dt * simulation_.speed;
    if (simulation_.time_s >= sol.cycle_time_s) {
      simulation_.time_s = sol.cycle_time_s;
      simulation_.playing = false;
    }
  }
  if (simulation_.joints_before) {
    // Playback moves the robot without touching the undo history: Stop restores it.
    const JointVector q = joints_at(sol, simulation_.time_s);
    if (q.size() == robot->dof()) (void)robot->set_joints(q);
    if (pendant_.robot == sol.robot_name) sync_pendant_from_robot(true);
  }
}

void Editor::path_window() {
  // Along the bottom of the work area: the robot and the pendant stay in view.
  ImGui::SetNextWindowPos(ImVec2(318, std::max(80.0f, display_.y - 400)), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::clamp(display_.x - 760.0f, 300.0f, 600.0f), 370), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Path and simulation", &show_paths_)) {
    ImGui::End();
    return;
  }
  WorkCell& cell = document_.cell();
  if (cell.paths.empty()) {
    ImGui::TextDisabled("No path yet: use the pendant's Learn TP.");
    ImGui::End();
    return;
  }
  if (!cell.find_path(current_path_)) current_path_ = cell.paths.front().name;
  ImGui::SetNextItemWidth(200);
  if (ImGui::BeginCombo("Path", current_path_.c_str())) {
    for (const Path& p : cell.paths)
      if (ImGui::Selectable(p.name.c_str(), p.name == current_path_)) {
        stop_simulation();
        current_path_ = p.name;
        simulation_.solution.reset();
      }
    ImGui::EndCombo();
  }
  Path* path = cell.find_path(current_path_);
  ImGui::SameLine();
  ImGui::Text("robot %s, %zu targets", path->robot.c_str(), path->moves.size());

  std::optional<std::size_t> move_up, move_down, remove;
  bool edited = false;
  // Tall enough for eight lines without scrolling (a circular move takes two, its
  // via point under its target); longer paths scroll.
  const float row_height = ImGui::GetFrameHeightWithSpacing();
  std::size_t lines = 0;
  for (const PathMove& m : path->moves) lines += m.type == MoveType::circular ? 2 : 1;
  const float table_height = row_height * (float(std::min<std::size_t>(lines, 8)) + 1.4f);
  if (ImGui::BeginTable("##moves", 6, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY,
                        ImVec2(0, table_height))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 22);
    ImGui::TableSetupColumn("target");
    ImGui::TableSetupColumn("move", ImGuiTableColumnFlags_WidthFixed, 90);
    ImGui::TableSetupColumn("speed", ImGuiTableColumnFlags_WidthFixed, 90);
    ImGui::TableSetupColumn("zone", ImGuiTableColumnFlags_WidthFixed, 70);
    ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 86);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < path->moves.size(); ++i) {
      PathMove& m = path->moves[i];
      const std::string id = "path.move." + std::to_string(i + 1);
      ImGui::PushID(int(i));
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("%zu", i + 1);
      ImGui::TableSetColumnIndex(1);
      std::string name = m.target;
      ImGui::SetNextItemWidth(-1);
      const bool renamed = ImGui::InputText("##name", &name, ImGuiInputTextFlags_EnterReturnsTrue);
      probe_.record(id + ".name");
      if (renamed && name != m.target && !name.empty()) {
        // Renaming a target renames its node; every move that uses it follows.
        if (auto node = cell.scene.find(m.target)) {
          document_.checkpoint("Rename " + m.target);
          const std::string old = m.target;
          if (Status s = cell.rename_node(*node, name); !s) {
            set_status(s.message());
          } else if (selected_ == old) {
            selected_ = name;
          }
        }
      }
      if (!cell.scene.find(m.target)) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "missing target");
      if (m.type == MoveType::circular) {
        // The arc runs from the previous target through the via point to this one.
        ImGui::SetNextItemWidth(-1);
        const bool via_open = ImGui::BeginCombo("##via", ("via " + m.via).c_str());
        probe_.record(id + ".via");
        if (via_open) {
          for (const std::string& candidate : via_candidates(cell.scene, m.target)) {
            if (ImGui::Selectable(candidate.c_str(), candidate == m.via) && candidate != m.via) {
              document_.checkpoint("Via point of " + m.target);
              m.via = candidate;
              edited = true;
            }
            probe_.record(id + ".via." + candidate);
          }
          ImGui::EndCombo();
        }
        if (!cell.scene.find(m.via)) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "missing via point");
      }
      ImGui::TableSetColumnIndex(2);
      ImGui::SetNextItemWidth(-1);
      const bool type_open = ImGui::BeginCombo("##type", std::string(to_string(m.type)).c_str());
      probe_.record(id + ".type");
      if (type_open) {
        for (MoveType t : {MoveType::joint, MoveType::linear, MoveType::circular}) {
          // Circular keeps a via point the move already names (files may give one to
          // any move); other types drop it.
          const std::string via = t != MoveType::circular ? std::string()
                                  : !m.via.empty()            ? m.via
                                                              : first_via(cell.scene, *path, i);
          const bool possible = t != MoveType::circular || !via.empty();
          if (ImGui::Selectable(std::string(to_string(t)).c_str(), t == m.type,
                                possible ? 0 : ImGuiSelectableFlags_Disabled) &&
              t != m.type) {
            document_.checkpoint("Move type of " + m.target);
            m.type = t;
            m.via = via;
            edited = true;
          }
          if (!possible && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("A circular move passes through a third target point: teach one first");
          probe_.record(id + ".type." + std::string(to_string(t)));
        }
        ImGui::EndCombo();
      }
      ImGui::TableSetColumnIndex(3);
      ImGui::SetNextItemWidth(-1);
      double speed = m.speed;
      const bool speed_changed = ImGui::InputDouble(m.type == MoveType::joint ? "##pct" : "##mms", &speed, 0, 0,
                                                    m.type == MoveType::joint ? "%.0f %%" : "%.0f mm/s");
      probe_.record(id + ".speed");
      if (speed_changed && speed > 0 && std::isfinite(speed)) {
        begin_edit("Speed of " + m.target);
        m.speed = speed;
        edited = true;
      }
      ImGui::TableSetColumnIndex(4);
      ImGui::SetNextItemWidth(-1);
      double zone = m.zone_mm;
      const bool zone_changed = ImGui::InputDouble("##zone", &zone, 0, 0, m.zone_mm > 0 ? "%g mm" : "fine");
      probe_.record(id + ".zone");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Blend radius (mm): the robot rounds the target within it; 0 is a fine point (it stops)");
      if (zone_changed && zone >= 0 && std::isfinite(zone)) {
        begin_edit("Zone of " + m.target);
        m.zone_mm = zone;
        edited = true;
      }
      ImGui::TableSetColumnIndex(5);
      if (ImGui::ArrowButton("##up", ImGuiDir_Up)) move_up = i;
      probe_.record(id + ".up");
      ImGui::SameLine();
      if (ImGui::ArrowButton("##down", ImGuiDir_Down)) move_down = i;
      probe_.record(id + ".down");
      ImGui::SameLine();
      if (ImGui::SmallButton("x")) remove = i;
      probe_.record(id + ".remove");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Remove from the path (the target point stays)");
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (move_up && *move_up > 0) {
    document_.checkpoint("Reorder " + current_path_);
    cell.swap_moves(*path, *move_up, *move_up - 1);
    edited = true;
  }
  if (move_down && *move_down + 1 < path->moves.size()) {
    document_.checkpoint("Reorder " + current_path_);
    cell.swap_moves(*path, *move_down, *move_down + 1);
    edited = true;
  }
  if (remove) {
    document_.checkpoint("Remove " + path->moves[*remove].target + " from " + current_path_);
    cell.erase_move(*path, *remove);
    edited = true;
  }
  if (edited) {
    stop_simulation();
    simulation_.solution.reset();
  }

  ImGui::Spacing();
  ImGui::TextDisabled("Simulation");
  ImGui::Separator();
  if (ImGui::Button(simulation_.playing ? "Pause" : "Play", ImVec2(70, 0))) {
    if (!simulation_.solution) solve_current_path();
    if (simulation_.solution && simulation_.time_s >= simulation_.solution->cycle_time_s) simulation_.time_s = 0;
    simulation_.playing = simulation_.solution && !simulation_.playing;
  }
  probe_.record("sim.play");
  ImGui::SameLine();
  const bool step = ImGui::Button("Step", ImVec2(60, 0));
  probe_.record("sim.step");
  if (step) {
    // To the next target's arrival time.
    if (!simulation_.solution) solve_current_path();
    if (simulation_.solution) {
      simulation_.playing = false;
      if (!simulation_.joints_before)
        if (auto n = cell.scene.find(simulation_.solution->robot_name))
          if (Robot* r = as_robot(cell.scene.object(*n))) simulation_.joints_before = r->joints();
      for (const TargetSolution& t : simulation_.solution->targets)
        if (t.end_time_s > simulation_.time_s + 1e-9) {
          simulation_.time_s = t.end_time_s;
          break;
        }
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Stop", ImVec2(60, 0))) stop_simulation();
  probe_.record("sim.stop");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  float speed = float(simulation_.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 4.0f, "%.1fx")) simulation_.speed = speed;
  probe_.record("sim.speed");
  if (simulation_.solution) {
    const PathSolution& s = *simulation_.solution;
    const float progress = s.cycle_time_s > 0 ? float(simulation_.time_s / s.cycle_time_s) : 0.0f;
    char text[64];
    std::snprintf(text, sizeof text, "%.2f / %.2f s", simulation_.time_s, s.cycle_time_s);
    ImGui::ProgressBar(progress, ImVec2(-1, 0), text);
    probe_.record("sim.progress");
    simulation_.shown_progress = progress;
    ImGui::Text("solver %s; %s; %d errors, %d warnings", s.solver_id.c_str(),
                s.complete() ? "runs as programmed" : "cannot run as programmed", s.count(Severity::error),
                s.count(Severity::warning));
    ImGui::BeginChild("##findings", ImVec2(0, 0), true);
    for (std::size_t k = 0; k < s.findings.size(); ++k) {
      const Finding& f = s.findings[k];
      const ImVec4 colour = f.severity == Severity::error     ? ImVec4(1, 0.35f, 0.3f, 1)
                            : f.severity == Severity::warning ? ImVec4(1, 0.8f, 0.3f, 1)
                                                              : ImVec4(0.7f, 0.8f, 1, 1);
      const std::string where = f.segment < int(s.targets.size()) ? s.targets[std::size_t(f.segment)].target : "?";
      ImGui::TextColored(colour, "[%s] %s, move %d (%s) at %.0f%%: %s", std::string(to_string(f.severity)).c_str(),
                         std::string(to_string(f.kind)).c_str(), f.segment + 1, where.c_str(), f.fraction * 100,
                         f.message.c_str());
      probe_.record("sim.finding." + std::to_string(k + 1));
    }
    if (s.findings.empty()) ImGui::TextDisabled("No findings.");
    ImGui::EndChild();
  } else if (!simulation_.error.empty()) {
    ImGui::TextWrapped("%s", simulation_.error.c_str());
  }
  ImGui::End();
}

}  // namespace ukms::gui
