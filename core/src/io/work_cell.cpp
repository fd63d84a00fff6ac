#include "ukms/io/work_cell.hpp"

#include "ukms/scene/robot.hpp"

namespace ukms {

const Path* WorkCell::find_path(std::string_view name) const {
  for (const Path& p : paths)
    if (p.name == name) return &p;
  return nullptr;
}

Path* WorkCell::find_path(std::string_view name) {
  for (Path& p : paths)
    if (p.name == name) return &p;
  return nullptr;
}

Expected<NodeId> WorkCell::robot_node(std::string_view name) const {
  std::vector<NodeId> robots;
  std::string names;
  for (NodeId id : scene.preorder())
    if (as_robot(scene.object(id))) {
      robots.push_back(id);
      names += (names.empty() ? "'" : ", '") + scene.name(id) + "'";
    }
  if (robots.empty()) return Error{"the cell has no robot"};
  if (name.empty()) {
    if (robots.size() == 1) return robots.front();
    return Error{"the cell has several robots (" + names + "): choose one with --robot"};
  }
  for (NodeId id : robots)
    if (scene.name(id) == name) return id;
  return Error{"no robot named '" + std::string(name) + "'; the cell has " + names};
}

}  // namespace ukms
