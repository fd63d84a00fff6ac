#pragma once
// The work-cell document (DESIGN.md section 2): the scene, the paths, the
// per-robot solver choice and the view settings.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ukms/motion/path.hpp"
#include "ukms/scene/scene.hpp"

namespace ukms {

struct ViewSettings {
  std::string view = "iso";  ///< iso, front, side, top
  bool perspective = true;
  bool show_grid = true;
  bool show_link_frames = false;
};

struct WorkCell {
  Scene scene;
  std::vector<Path> paths;
  /// Robot node name -> pinned solver id.
  std::map<std::string, std::string> solver_choice;
  ViewSettings view;
  /// Where it was loaded from (empty for a new cell).
  std::filesystem::path source;

  const Path* find_path(std::string_view name) const;
  Path* find_path(std::string_view name);

  /// The robot node called `name`; with an empty name, the only robot of the cell.
  /// The error says which robots exist when the choice is ambiguous or wrong.
  Expected<NodeId> robot_node(std::string_view name = {}) const;
};

}  // namespace ukms
