// The scene panel: the object tree, the property editor generated from each
// type's declared properties, moving and rotating (thesis 4.2.4), attach/detach.
#include <algorithm>
#include <functional>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui/editor.hpp"
#include "ukms/scene/robot.hpp"

namespace ukms::gui {
namespace {

void section(const char* title) {
  ImGui::Spacing();
  ImGui::TextDisabled("%s", title);
  ImGui::Separator();
}

std::string label_with_unit(const PropertyInfo& p) {
  std::string l = p.label.empty() ? p.key : p.label;
  if (!p.unit.empty()) l += " (" + p.unit + ")";
  return l + "##" + p.key;
}

}  // namespace

void Editor::scene_panel() {
  ImGui::Begin("Scene", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings |
                                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus);
  Scene& scene = document_.cell().scene;
  ImGui::BeginChild("##tree", ImVec2(0, ImGui::GetContentRegionAvail().y * 0.38f), true);
  // Depth-first, so children sit under their parent.
  std::function<void(NodeId)> node_row = [&](NodeId n) {
    const std::string& name = scene.name(n);
    const auto kids = scene.children(n);
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth |
                               ImGuiTreeNodeFlags_DefaultOpen;
    if (kids.empty()) flags |= ImGuiTreeNodeFlags_Leaf;
    if (name == selected_) flags |= ImGuiTreeNodeFlags_Selected;
    const std::string label = name + "  [" + std::string(scene.object(n).type_id()) + "]##" + name;
    const bool open = ImGui::TreeNodeEx(label.c_str(), flags);
    probe_.record("tree." + name);
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) select(name);
    if (open) {
      for (NodeId c : std::vector<NodeId>(kids.begin(), kids.end())) node_row(c);
      ImGui::TreePop();
    }
  };
  for (NodeId c : std::vector<NodeId>(scene.children(kRootNode).begin(), scene.children(kRootNode).end())) node_row(c);
  ImGui::EndChild();

  if (auto n = selected_node()) {
    ImGui::BeginChild("##properties");
    property_editor(*n);
    ImGui::EndChild();
  } else {
    ImGui::TextDisabled("Select an object (click it in the view or here).");
  }
  ImGui::End();
}

void Editor::property_editor(NodeId node) {
  Scene& scene = document_.cell().scene;
  Object3D& object = scene.object(node);
  const std::string node_name = scene.name(node);

  std::string name = node_name;
  if (ImGui::InputText("Name", &name, ImGuiInputTextFlags_EnterReturnsTrue) && name != node_name && !name.empty()) {
    document_.checkpoint("Rename " + node_name);
    if (Status s = document_.cell().rename_node(node, name); !s) {
      set_status(s.message());
    } else {
      if (pendant_.robot == node_name) pendant_.robot = name;
      selected_ = name;
    }
  }
  ImGui::TextDisabled("type %s", std::string(object.type_id()).c_str());

  std::string group;
  for (const PropertyInfo& info : object.properties()) {
    if (info.group != group) {
      group = info.group;
      section(group.empty() ? "Properties" : group.c_str());
    }
    auto value = object.get(info.key);
    if (!value) continue;
    PropertyValue v = *value;
    bool changed = false;
    if (info.read_only) ImGui::BeginDisabled();
    const std::string label = label_with_unit(info);
    switch (info.type) {
      case PropertyType::number: {
        double& d = std::get<double>(v);
        changed = ImGui::InputDouble(label.c_str(), &d, 0, 0, "%.3f");
        break;
      }
      case PropertyType::integer: {
        long long& i = std::get<long long>(v);
        changed = ImGui::InputScalar(label.c_str(), ImGuiDataType_S64, &i);
        break;
      }
      case PropertyType::boolean: changed = ImGui::Checkbox(label.c_str(), &std::get<bool>(v)); break;
      case PropertyType::colour: {
        Colour& c = std::get<Colour>(v);
        float rgba[4] = {c.r, c.g, c.b, c.a};
        changed = ImGui::ColorEdit4(label.c_str(), rgba);
        c = {rgba[0], rgba[1], rgba[2], rgba[3]};
        break;
      }
      case PropertyType::enumeration: {
        std::string& s = std::get<std::string>(v);
        if (ImGui::BeginCombo(label.c_str(), s.c_str())) {
          for (const std::string& option : info.options)
            if (ImGui::Selectable(option.c_str(), option == s)) {
              s = option;
              changed = true;
            }
          ImGui::EndCombo();
        }
        break;
      }
      case PropertyType::text: changed = ImGui::InputText(label.c_str(), &std::get<std::string>(v)); break;
      case PropertyType::pose: {
        PoseValue& p = std::get<PoseValue>(v);
        ImGui::TextUnformatted((info.label.empty() ? info.key : info.label).c_str());
        ImGui::PushID(info.key.c_str());
        const char* names[] = {"x (mm)", "y (mm)", "z (mm)", "yaw (deg)", "pitch (deg)", "roll (deg)"};
        double* fields[] = {&p.x, &p.y, &p.z, &p.yaw, &p.pitch, &p.roll};
        for (int k = 0; k < 6; ++k) {
          changed |= ImGui::InputDouble(names[k], fields[k], 0, 0, "%.3f");
          probe_.record("property." + info.key + "." + std::to_string(k));
        }
        ImGui::PopID();
        break;
      }
      case PropertyType::number_list: {
        auto& list = std::get<std::vector<double>>(v);
        ImGui::TextUnformatted(label.substr(0, label.find("##")).c_str());
        ImGui::PushID(info.key.c_str());
        for (std::size_t k = 0; k < list.size(); ++k) {
          ImGui::PushID(int(k));
          changed |= ImGui::InputDouble(("[" + std::to_string(k + 1) + "]").c_str(), &list[k], 0, 0, "%.3f");
          ImGui::PopID();
        }
        ImGui::PopID();
        break;
      }
      case PropertyType::table: {
        auto& rows = std::get<std::vector<std::vector<double>>>(v);
        ImGui::TextUnformatted(label.substr(0, label.find("##")).c_str());
        const int cols = int(info.columns.size());
        if (cols > 0 && ImGui::BeginTable(label.c_str(), cols, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
          for (const TableColumn& c : info.columns)
            ImGui::TableSetupColumn((c.key + (c.unit.empty() ? "" : " " + c.unit)).c_str());
          ImGui::TableHeadersRow();
          for (std::size_t r = 0; r < rows.size(); ++r) {
            ImGui::TableNextRow();
            for (int c = 0; c < cols && c < int(rows[r].size()); ++c) {
              ImGui::TableSetColumnIndex(c);
              ImGui::PushID(int(r * 64 + std::size_t(c)));
              ImGui::SetNextItemWidth(-1);
              const TableColumn& col = info.columns[std::size_t(c)];
              double& cell = rows[r][std::size_t(c)];
              if (!col.options.empty()) {
                const int index = std::clamp(int(cell), 0, int(col.options.size()) - 1);
                if (ImGui::BeginCombo("##e", col.options[std::size_t(index)].c_str())) {
                  for (std::size_t o = 0; o < col.options.size(); ++o)
                    if (ImGui::Selectable(col.options[o].c_str(), int(o) == index)) {
                      cell = double(o);
                      changed = true;
                    }
                  ImGui::EndCombo();
                }
              } else {
                changed |= ImGui::InputDouble("##v", &cell, 0, 0, "%.2f");
              }
              ImGui::PopID();
            }
          }
          ImGui::EndTable();
        }
        break;
      }
    }
    if (info.read_only) ImGui::EndDisabled();
    if (ImGui::IsItemHovered() && !info.description.empty()) ImGui::SetTooltip("%s", info.description.c_str());
    if (changed && !info.read_only) {
      begin_edit("Edit " + node_name + " " + (info.label.empty() ? info.key : info.label));
      if (Status s = object.set(info.key, v); !s) set_status(s.message());
      if (as_robot(object) && pendant_.robot == node_name) sync_pendant_from_robot(false);
    }
  }
  transform_tools(node);
  attachment_editor(node);
  ImGui::Spacing();
  if (ImGui::Button("Delete object")) delete_selection();
}

void Editor::transform_tools(NodeId node) {
  section("Move (world axes) and rotate (own axes)");
  ImGui::SetNextItemWidth(100);
  ImGui::InputDouble("step mm", &translate_step_mm_, 0, 0, "%.1f");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("step deg", &rotate_step_deg_, 0, 0, "%.1f");
  Scene& scene = document_.cell().scene;
  const std::string name = scene.name(node);
  const char* axes[] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a) {
    ImGui::PushID(a);
    for (int sign : {-1, 1}) {
      const std::string label = std::string(sign < 0 ? "-" : "+") + axes[a];
      if (ImGui::Button(label.c_str(), ImVec2(40, 0))) {
        // Translation along a world axis: world_T_new = T(delta) world_T_object.
        Object3D& o = scene.object(node);
        const Pose world = scene.world_T_node(node);
        const Pose parent_world = world * o.origin().inverse();
        Vector3 delta = Vector3::Zero();
        delta[a] = sign * translate_step_mm_;
        document_.checkpoint("Move " + name);
        o.set_origin(parent_world.inverse() * make_pose(delta) * world);
      }
      ImGui::SameLine();
    }
    for (int sign : {-1, 1}) {
      const std::string label = std::string(sign < 0 ? "-R" : "+R") + axes[a];
      if (ImGui::Button(label.c_str(), ImVec2(44, 0))) {
        // Rotation about the object's own axis: origin * R.
        Object3D& o = scene.object(node);
        const double angle = deg_to_rad(sign * rotate_step_deg_);
        const Matrix3 R = a == 0 ? rot_x(angle) : a == 1 ? rot_y(angle) : rot_z(angle);
        document_.checkpoint("Rotate " + name);
        o.set_origin(o.origin() * make_pose(Vector3::Zero(), R));
      }
      if (sign < 0) ImGui::SameLine();
    }
    ImGui::PopID();
  }
}

void Editor::attachment_editor(NodeId node) {
  Scene& scene = document_.cell().scene;
  section("Attached to");
  const NodeId parent = scene.parent(node);
  const std::string current = parent == kRootNode ? "world" : scene.name(parent);
  std::optional<std::pair<NodeId, int>> chosen;
  ImGui::SetNextItemWidth(170);
  if (ImGui::BeginCombo("##parent", current.c_str())) {
    if (ImGui::Selectable("world (detach)", parent == kRootNode)) chosen = std::pair{kRootNode, kObjectFrame};
    for (NodeId n : scene.preorder()) {
      if (n == node) continue;
      const Robot* robot = as_robot(scene.object(n));
      if (ImGui::Selectable(scene.name(n).c_str(), n == parent)) chosen = std::pair{n, robot ? 0 : kObjectFrame};
    }
    ImGui::EndCombo();
  }
  if (parent != kRootNode) {
    if (const Robot* robot = as_robot(scene.object(parent))) {
      int link = scene.parent_link(node);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(90);
      if (ImGui::SliderInt("link", &link, 0, robot->dof() + 1)) chosen = std::pair{parent, link};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("0 = base frame, %d = flange, %d = tool", robot->dof(), robot->dof() + 1);
    }
  }
  if (chosen) {
    const std::string name = scene.name(node);
    document_.checkpoint(chosen->first == kRootNode ? "Detach " + name : "Attach " + name);
    if (Status s = scene.attach(node, chosen->first, chosen->second, true); !s) set_status(s.message());
    else set_status(chosen->first == kRootNode ? "Detached " + name : "Attached " + name + " to " + scene.name(chosen->first));
  }
}

}  // namespace ukms::gui
