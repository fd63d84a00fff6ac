#pragma once
// What the shell's UI tests start from: case study one as a file of their own, and
// the robot the editor has open.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gui/editor.hpp"
#include "scratch_dir.hpp"
#include "ukms/scene/robot.hpp"

namespace ukms::test {

/// examples/case_study_1.yaml written to this process' scratch folder as `name`, with
/// the first `from` replaced by `to` (nothing replaced when `from` is empty).
inline std::filesystem::path case_study_one_file(const std::string& name,
                                                 const std::string& from = "",
                                                 const std::string& to = "") {
  std::ifstream in(std::filesystem::path(UKMS_SOURCE_DIR) / "examples" / "case_study_1.yaml");
  std::stringstream read;
  read << in.rdbuf();
  std::string text = read.str();
  if (!from.empty()) {
    const auto at = text.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, "case_study_1.yaml no longer holds '" << from << "'");
    text.replace(at, from.size(), to);
  }
  const std::filesystem::path file = scratch_dir("shell") / name;
  std::ofstream(file) << text;
  return file;
}

/// The robot of the cell open in the editor.
inline Robot& robot_of(gui::Editor& editor) {
  WorkCell& cell = editor.document().cell();
  return *as_robot(cell.scene.object(*cell.robot_node()));
}

}  // namespace ukms::test
