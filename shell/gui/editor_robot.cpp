// The robot side of the editor (thesis 4.2.5, 5.3.1, 5.3.3): the pendant with joint
// sliders, the end-effector pose, Home, Inverse and Learn TP; the inverse-kinematics
// solutions dialog; the solver choice per robot; the GPF model wizard.
#include <algorithm>
#include <cmath>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui/editor.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/scene/robot.hpp"
#include "ukms/scene/target_point.hpp"

namespace ukms::gui {
namespace {

double to_display(const Chain& chain, int i, double q) {
  return chain.row(i).type == JointType::revolute ? rad_to_deg(q) : q;
}
double from_display(const Chain& chain, int i, double v) {
  return chain.row(i).type == JointType::revolute ? deg_to_rad(v) : v;
}

/// The solvers a robot may use, and the one in force: the cell's pin when it is
/// among them, else the first (DESIGN.md section 3, "Solver choice").
std::vector<const IkSolver*> candidate_solvers(const Registry& registry, const Robot& robot) {
  return registry.solvers_for(robot.chain(), robot.preferred_solvers());
}

const IkSolver* active_solver(const Registry& registry, const WorkCell& cell, const std::string& name,
                              const Robot& robot) {
  const auto candidates = candidate_solvers(registry, robot);
  if (auto it = cell.solver_choice.find(name); it != cell.solver_choice.end())
    for (const IkSolver* s : candidates)
      if (s->id() == it->second) return s;
  return candidates.empty() ? nullptr : candidates.front();
}

std::string flags_text(const IkSolution& s, const Chain& chain) {
  std::string out;
  for (const std::string& f : flag_names(s.flags)) out += (out.empty() ? "" : ", ") + f;
  for (int j : s.joints_outside_limits) {
    (void)chain;
    out += (out.empty() ? "" : ", ") + std::string("J") + std::to_string(j + 1) + " outside limits";
  }
  return out;
}

}  // namespace

std::optional<NodeId> Editor::pendant_robot() const {
  const Scene& scene = document_.cell().scene;
  if (auto n = selected_node(); n && as_robot(scene.object(*n))) return n;
  if (!pendant_.robot.empty())
    if (auto n = scene.find(pendant_.robot); n && as_robot(scene.object(*n))) return n;
  if (auto only = document_.cell().robot_node()) return *only;
  return std::nullopt;
}

void Editor::sync_pendant_from_robot(bool force_pose) {
  auto node = document_.cell().scene.find(pendant_.robot);
  if (!node) return;
  const Robot* robot = as_robot(document_.cell().scene.object(*node));
  if (!robot) return;
  const Chain& chain = robot->chain();
  pendant_.joints.resize(std::size_t(robot->dof()));
  for (int i = 0; i < robot->dof(); ++i) pendant_.joints[std::size_t(i)] = to_display(chain, i, robot->joints()[i]);
  if (force_pose || !pendant_.pose_edited) {
    pendant_.pose = pose_to_values(pendant_.convention, forward_kinematics(chain, robot->joints()));
    pendant_.pose_edited = false;
  }
}

void Editor::solver_choice(NodeId robot_node) {
  Scene& scene = document_.cell().scene;
  const Robot* robot = as_robot(scene.object(robot_node));
  const std::string name = scene.name(robot_node);
  const auto candidates = candidate_solvers(registry_, *robot);
  const IkSolver* active = active_solver(registry_, document_.cell(), name, *robot);
  ImGui::SetNextItemWidth(220);
  const std::string preview = active ? std::string(active->id()) : "(none supports this robot)";
  if (ImGui::BeginCombo("Solver", preview.c_str())) {
    for (const IkSolver* s : candidates) {
      const std::string label = std::string(s->id()) + "  - " + std::string(s->label());
      if (ImGui::Selectable(label.c_str(), s == active) && s != active) {
        document_.checkpoint("Solver " + std::string(s->id()) + " for " + name);
        document_.cell().solver_choice[name] = std::string(s->id());
        set_status("Solver for " + name + ": " + std::string(s->id()));
        if (pendant_.show_ik_dialog) solve_inverse();  // the result shown immediately
      }
    }
    ImGui::EndCombo();
  }
  probe_.record("pendant.solver");
  if (ImGui::IsItemHovered()) {
    std::string why;
    for (const IkSolver* s : registry_.solvers())
      if (Support sup = s->supports(robot->chain()); !sup.yes)
        why += std::string(s->id()) + ": " + sup.reason + "\n";
    if (!why.empty()) ImGui::SetTooltip("Not offered:\n%s", why.c_str());
  }
}

void Editor::pendant_window() {
  ImGui::SetNextWindowPos(ImVec2(display_.x - 430, 80), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 560), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Pendant", &show_pendant_)) {
    ImGui::End();
    return;
  }
  auto node = pendant_robot();
  if (!node) {
    ImGui::TextDisabled("No robot in the cell.");
    ImGui::End();
    return;
  }
  Scene& scene = document_.cell().scene;
  Robot* robot = as_robot(scene.object(*node));
  if (pendant_.robot != scene.name(*node)) {
    pendant_.robot = scene.name(*node);
    sync_pendant_from_robot(true);
  }
  if (int(pendant_.joints.size()) != robot->dof()) sync_pendant_from_robot(true);
  const Chain& chain = robot->chain();
  ImGui::Text("Robot: %s", pendant_.robot.c_str());
  solver_choice(*node);

  ImGui::Spacing();
  ImGui::TextDisabled("Joint values");
  ImGui::Separator();
  bool moved = false;
  for (int i = 0; i < robot->dof(); ++i) {
    const DhRow& row = chain.row(i);
    double lo = to_display(chain, i, row.min), hi = to_display(chain, i, row.max);
    double& v = pendant_.joints[std::size_t(i)];
    const std::string label = "J" + std::to_string(i + 1) + (row.type == JointType::revolute ? " (deg)" : " (mm)");
    ImGui::SetNextItemWidth(250);
    const bool outside = v < lo - 1e-9 || v > hi + 1e-9;
    if (outside) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.55f, 0.15f, 0.1f, 1));
    if (ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &v, &lo, &hi, "%.3f")) moved = true;
    if (outside) ImGui::PopStyleColor();
    probe_.record("pendant.joint." + std::to_string(i + 1));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("limits %.1f .. %.1f; Ctrl+click to type", lo, hi);
  }
  if (moved) {
    begin_edit("Jog " + pendant_.robot);
    JointVector q(robot->dof());
    for (int i = 0; i < robot->dof(); ++i) q[i] = from_display(chain, i, pendant_.joints[std::size_t(i)]);
    if (Status s = robot->set_joints(q); !s) set_status(s.message());
    pendant_.pose_edited = false;
    sync_pendant_from_robot(true);
  }

  ImGui::Spacing();
  ImGui::TextDisabled("End-effector (tool in the robot base frame)");
  ImGui::Separator();
  ImGui::SetNextItemWidth(160);
  if (ImGui::BeginCombo("Convention", std::string(to_string(pendant_.convention)).c_str())) {
    for (Convention c : all_conventions())
      if (ImGui::Selectable(std::string(to_string(c)).c_str(), c == pendant_.convention)) {
        // Keep the pose the user typed: convert it, do not reset it from FK.
        auto pose = pose_from_values(pendant_.convention, pendant_.pose);
        pendant_.convention = c;
        if (pose) pendant_.pose = pose_to_values(c, *pose);
      }
    ImGui::EndCombo();
  }
  const auto names = value_names(pendant_.convention);
  pendant_.pose.resize(std::size_t(value_count(pendant_.convention)));
  for (std::size_t k = 0; k < pendant_.pose.size(); ++k) {
    ImGui::SetNextItemWidth(160);
    const std::string label = std::string(names[k]) + "##pose" + std::to_string(k);
    if (ImGui::InputDouble(label.c_str(), &pendant_.pose[k], 0, 0, "%.3f")) pendant_.pose_edited = true;
    probe_.record("pendant.pose." + std::to_string(k));
  }

  ImGui::Spacing();
  ImGui::Separator();
  if (ImGui::Button("Home", ImVec2(90, 0))) {
    document_.checkpoint("Home " + pendant_.robot);
    (void)robot->set_joints(robot->home());
    sync_pendant_from_robot(true);
    set_status(pendant_.robot + " at home");
  }
  probe_.record("pendant.home");
  ImGui::SameLine();
  if (ImGui::Button("Inverse", ImVec2(90, 0))) solve_inverse();
  probe_.record("pendant.inverse");
  ImGui::SameLine();
  if (ImGui::Button("Learn TP", ImVec2(90, 0))) learn_target();
  probe_.record("pendant.learn");
  ImGui::SameLine();
  if (ImGui::Button("From FK", ImVec2(80, 0))) sync_pendant_from_robot(true);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show the pose of the current joints again");
  ImGui::End();
}

void Editor::solve_inverse() {
  auto node = pendant_robot();
  if (!node) return;
  const Robot* robot = as_robot(document_.cell().scene.object(*node));
  const IkSolver* solver = active_solver(registry_, document_.cell(), pendant_.robot, *robot);
  if (!solver) {
    set_status("No loaded solver supports " + pendant_.robot + " (see Plugins)");
    return;
  }
  auto target = pose_from_values(pendant_.convention, pendant_.pose);
  if (!target) {
    set_status("Pose: " + target.error().message);
    return;
  }
  IkOptions options;
  options.seed = robot->joints();
  pendant_.ik = solver->solve(robot->chain(), *target, options);
  pendant_.ik_solver = std::string(solver->id());
  pendant_.show_ik_dialog = true;
  pendant_.chosen_solution = -1;
  set_status(pendant_.ik->status == IkStatus::ok
                 ? std::to_string(pendant_.ik->solutions.size()) + " solutions (" + pendant_.ik_solver + ")"
                 : std::string(to_string(pendant_.ik->status)) + ": " + pendant_.ik->message);
}

void Editor::ik_dialog() {
  // Beside the pendant, not over it: both stay usable.
  ImGui::SetNextWindowSize(ImVec2(std::clamp(display_.x - 760.0f, 300.0f, 560.0f), 330), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(318, std::max(80.0f, display_.y - 380)), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Inverse kinematics solutions", &pendant_.show_ik_dialog)) {
    ImGui::End();
    return;
  }
  auto node = pendant_robot();
  if (!node || !pendant_.ik) {
    ImGui::End();
    return;
  }
  Robot* robot = as_robot(document_.cell().scene.object(*node));
  const Chain& chain = robot->chain();
  const IkResult& r = *pendant_.ik;
  ImGui::Text("%s: %s, %zu solutions", pendant_.ik_solver.c_str(), std::string(to_string(r.status)).c_str(),
              r.solutions.size());
  if (!r.message.empty()) ImGui::TextWrapped("%s", r.message.c_str());
  const int dof = chain.dof();
  const int cols = 1 + dof + 3 + 2;
  std::optional<int> clicked;
  if (ImGui::BeginTable("##solutions", cols, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY,
                        ImVec2(0, -ImGui::GetFrameHeightWithSpacing() - 4))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 24);
    for (int i = 0; i < dof; ++i) ImGui::TableSetupColumn(("J" + std::to_string(i + 1)).c_str());
    for (const char* c : {"A", "E", "W"}) ImGui::TableSetupColumn(c, ImGuiTableColumnFlags_WidthFixed, 24);
    ImGui::TableSetupColumn("flags");
    ImGui::TableSetupColumn("error mm", ImGuiTableColumnFlags_WidthFixed, 70);
    ImGui::TableHeadersRow();
    for (std::size_t k = 0; k < r.solutions.size(); ++k) {
      const IkSolution& s = r.solutions[k];
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      const std::string id = std::to_string(k + 1) + "##sol";
      if (ImGui::Selectable(id.c_str(), pendant_.chosen_solution == int(k), ImGuiSelectableFlags_SpanAllColumns))
        clicked = int(k);
      probe_.record("ik.solution." + std::to_string(k + 1));
      for (int i = 0; i < dof; ++i) {
        ImGui::TableSetColumnIndex(1 + i);
        ImGui::Text("%.3f", to_display(chain, i, s.joints[i]));
      }
      const int aew[] = {s.configuration.arm, s.configuration.elbow, s.configuration.wrist};
      for (int c = 0; c < 3; ++c) {
        ImGui::TableSetColumnIndex(1 + dof + c);
        ImGui::TextUnformatted(aew[c] > 0 ? "+" : aew[c] < 0 ? "-" : "0");
      }
      ImGui::TableSetColumnIndex(1 + dof + 3);
      const std::string flags = flags_text(s, chain);
      if (!flags.empty()) ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "%s", flags.c_str());
      ImGui::TableSetColumnIndex(1 + dof + 4);
      ImGui::Text("%.2g", s.position_error_mm);
    }
    ImGui::EndTable();
  }
  if (clicked) {
    // Choosing a solution moves the robot (thesis 5.3.3).
    const IkSolution& s = r.solutions[std::size_t(*clicked)];
    document_.checkpoint("Move " + pendant_.robot + " to solution " + std::to_string(*clicked + 1));
    if (Status st = robot->set_joints(s.joints); !st) set_status(st.message());
    pendant_.chosen_solution = *clicked;
    const bool keep = pendant_.pose_edited;
    sync_pendant_from_robot(false);
    pendant_.pose_edited = keep;
    set_status("Solution " + std::to_string(*clicked + 1) + " (" + to_string(s.configuration) + ")");
  }
  if (ImGui::Button("Cancel", ImVec2(90, 0))) pendant_.show_ik_dialog = false;
  probe_.record("ik.cancel");
  ImGui::End();
}

void Editor::learn_target() {
  auto node = pendant_robot();
  if (!node) return;
  Scene& scene = document_.cell().scene;
  const Robot* robot = as_robot(scene.object(*node));
  auto object = registry_.create_object(TargetPoint::kTypeId);
  if (!object) {
    set_status("Learn TP: " + object.error().message);
    return;
  }
  document_.checkpoint("Learn TP");
  auto* target = dynamic_cast<TargetPoint*>(object->get());
  const Pose base_T_tool = forward_kinematics(robot->chain(), robot->joints());
  (*object)->set_origin(base_T_tool);  // attached to link 0: the origin is the base-frame pose
  if (target) {
    target->set_stored_joints(robot->chain(), robot->joints());
    target->set_robot(pendant_.robot);
    if (pendant_.chosen_solution >= 0) {
      // A chosen solution is pinned whole: its A, E, W, and its turns where a joint's
      // range holds more than one turn (else the turn is implied).
      const Chain& chain = robot->chain();
      target->set_pinned_configuration(configuration(chain, robot->joints()));
      bool multi_turn = false;
      for (const DhRow& r : chain.rows())
        multi_turn = multi_turn || (r.type == JointType::revolute && r.max - r.min > 2 * kPi);
      if (multi_turn) {
        std::vector<int> turns;
        for (int i = 0; i < chain.dof(); ++i) turns.push_back(turn_number(robot->joints()[i]));
        target->set_pinned_turns(std::move(turns));
      }
    }
  }
  // Name like the thesis' target points: P1, P2, ...
  int k = 1;
  while (scene.find("P" + std::to_string(k))) ++k;
  const std::string name = "P" + std::to_string(k);
  auto added = scene.add(std::move(*object), name, *node, 0);
  if (!added) {
    set_status(added.error().message);
    return;
  }
  WorkCell& cell = document_.cell();
  Path* path = cell.find_path(current_path_);
  if (!path) {
    for (Path& p : cell.paths)
      if (p.robot == pendant_.robot) path = &p;
  }
  if (!path) {
    cell.paths.push_back(Path{"path 1", pendant_.robot, {}});
    path = &cell.paths.back();
  }
  current_path_ = path->name;
  PathMove move;
  move.target = name;
  move.type = target ? target->move_type() : MoveType::joint;
  move.speed = target ? target->speed() : 100.0;
  if (move.type == MoveType::joint) move.speed = std::min(move.speed, 100.0);
  path->moves.push_back(move);
  simulation_.solution.reset();
  set_status("Learned " + name + " into " + path->name + " (" + std::to_string(path->moves.size()) + " targets)");
}

void Editor::gpf_wizard() {
  ImGui::SetNextWindowSize(ImVec2(640, 600), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Robot model (GPF)", &show_gpf_wizard_)) {
    ImGui::End();
    return;
  }
  if (!gpf_draft_) {
    auto made = registry_.create_object("robot.gpf");
    if (!made) {
      ImGui::TextWrapped("%s", made.error().message.c_str());
      ImGui::End();
      return;
    }
    gpf_draft_ = std::move(*made);
  }
  Object3D& draft = *gpf_draft_;
  Robot* robot = as_robot(draft);
  // Step 1 edits the first group the type declares after the common robot ones (the
  // joint frame selection), step 2 every other group (lengths and offsets).
  std::vector<PropertyInfo> family;
  for (const PropertyInfo& p : draft.properties())
    if (p.group != "Appearance" && p.group != "Placement" && p.group != "Robot" && p.group != "Motion" &&
        p.key != "joints" && p.key != "home" && p.key != "max_speed" && p.key != "max_acceleration" &&
        p.key != "solvers")
      family.push_back(p);
  const std::string first_group = family.empty() ? "" : family.front().group;
  ImGui::Text("Step %d of 2: %s", gpf_step_ + 1,
              gpf_step_ == 0 ? "select each joint's coordinate frame" : "enter the arm lengths and offsets");
  ImGui::Separator();
  // The fields scroll; the DH table and the buttons below them stay in view.
  const float row = ImGui::GetFrameHeightWithSpacing();
  ImGui::BeginChild("##gpf_fields", ImVec2(0, -row * (float(robot ? robot->chain().dof() : 0) + 4.5f)));
  for (const PropertyInfo& info : family) {
    if ((info.group == first_group) != (gpf_step_ == 0)) continue;
    auto value = draft.get(info.key);
    if (!value) continue;
    PropertyValue v = *value;
    bool changed = false;
    const std::string label = (info.label.empty() ? info.key : info.label) + (info.unit.empty() ? "" : " (" + info.unit + ")") +
                              "##gpf" + info.key;
    switch (info.type) {
      case PropertyType::number:
        changed = ImGui::InputDouble(label.c_str(), &std::get<double>(v), 0, 0, "%.3f");
        probe_.record("gpf." + info.key);
        break;
      case PropertyType::integer:
        changed = ImGui::InputScalar(label.c_str(), ImGuiDataType_S64, &std::get<long long>(v));
        probe_.record("gpf." + info.key);
        break;
      case PropertyType::boolean:
        changed = ImGui::Checkbox(label.c_str(), &std::get<bool>(v));
        probe_.record("gpf." + info.key);
        break;
      case PropertyType::text:
        changed = ImGui::InputText(label.c_str(), &std::get<std::string>(v));
        probe_.record("gpf." + info.key);
        break;
      case PropertyType::enumeration: {
        std::string& s = std::get<std::string>(v);
        const bool open = ImGui::BeginCombo(label.c_str(), s.c_str());
        probe_.record("gpf." + info.key);
        if (open) {
          for (const std::string& o : info.options) {
            if (ImGui::Selectable(o.c_str(), o == s)) {
              s = o;
              changed = true;
            }
            probe_.record("gpf." + info.key + "." + o);
          }
          ImGui::EndCombo();
        }
        break;
      }
      case PropertyType::number_list: {
        auto& list = std::get<std::vector<double>>(v);
        ImGui::TextUnformatted(label.substr(0, label.find("##")).c_str());
        for (std::size_t k = 0; k < list.size(); ++k) {
          ImGui::PushID(int(k) + 1000 * int(info.key.size()));
          ImGui::SetNextItemWidth(120);
          changed |= ImGui::InputDouble(("[" + std::to_string(k + 1) + "]##" + info.key).c_str(), &list[k], 0, 0, "%.2f");
          probe_.record("gpf." + info.key + "." + std::to_string(k + 1));
          if (k % 3 != 2 && k + 1 < list.size()) ImGui::SameLine();
          ImGui::PopID();
        }
        break;
      }
      default: ImGui::TextDisabled("%s: edit after adding", info.key.c_str()); break;
    }
    if (ImGui::IsItemHovered() && !info.description.empty()) ImGui::SetTooltip("%s", info.description.c_str());
    if (changed) {
      if (Status s = draft.set(info.key, v); !s) {
        gpf_error_ = s.message();
        set_status(s.message());
      } else {
        gpf_error_.clear();
      }
    }
  }
  ImGui::EndChild();
  // Why the last entry was refused (the model keeps its previous value).
  if (!gpf_error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", gpf_error_.c_str());
  // The live DH table of the model as it stands; the shown text is kept for tests.
  gpf_dh_shown_.clear();
  if (robot) {
    ImGui::Spacing();
    ImGui::TextDisabled("DH table (classic: theta offset, d, a, alpha)");
    const Chain& chain = robot->chain();
    if (ImGui::BeginTable("##dh", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
      for (const char* c : {"joint", "theta (deg)", "d (mm)", "a (mm)", "alpha (deg)"}) ImGui::TableSetupColumn(c);
      ImGui::TableHeadersRow();
      for (int i = 0; i < chain.dof(); ++i) {
        const DhRow& r = chain.row(i);
        char cells[5][32];
        std::snprintf(cells[0], sizeof cells[0], "%d%s", i + 1, r.type == JointType::prismatic ? " (P)" : "");
        std::snprintf(cells[1], sizeof cells[1], "%.2f", rad_to_deg(r.theta));
        std::snprintf(cells[2], sizeof cells[2], "%.2f", r.d);
        std::snprintf(cells[3], sizeof cells[3], "%.2f", r.a);
        std::snprintf(cells[4], sizeof cells[4], "%.2f", rad_to_deg(r.alpha));
        ImGui::TableNextRow();
        std::vector<std::string>& shown = gpf_dh_shown_.emplace_back();
        for (int c = 0; c < 5; ++c) {
          ImGui::TableSetColumnIndex(c);
          ImGui::TextUnformatted(cells[c]);
          shown.emplace_back(cells[c]);
        }
      }
      ImGui::EndTable();
    }
  }
  ImGui::Separator();
  if (gpf_step_ == 1) {
    if (ImGui::Button("< Back")) gpf_step_ = 0;
    probe_.record("gpf.back");
    ImGui::SameLine();
  }
  if (gpf_step_ == 0) {
    if (ImGui::Button("Next >")) gpf_step_ = 1;
    probe_.record("gpf.next");
  }
  if (gpf_step_ != 1) {
    ImGui::End();
    return;
  }
  const bool add = ImGui::Button("Add robot to the cell");
  probe_.record("gpf.add");
  if (add) {
    document_.checkpoint("Add GPF robot");
    Scene& scene = document_.cell().scene;
    const std::string name = scene.unique_name("robot");
    auto added = scene.add(std::move(gpf_draft_), name);
    if (added) {
      select(name);
      show_gpf_wizard_ = false;
      set_status("Added " + name + " (GPF model)");
    } else {
      set_status(added.error().message);
    }
  }
  ImGui::End();
}

}  // namespace ukms::gui
