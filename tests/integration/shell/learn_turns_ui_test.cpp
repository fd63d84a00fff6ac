// Learn TP on a robot with a joint that turns more than once: the turn of the chosen
// solution is what the programmer taught, so it is pinned on the target, saved with it,
// and the path arrives on that turn even where another turn is nearer.
#include <doctest/doctest.h>

#include <filesystem>

#include "case_study_cell.hpp"
#include "gui/headless_shell.hpp"
#include "ukms/io/cell_path.hpp"
#include "ukms/scene/robot.hpp"
#include "ukms/scene/target_point.hpp"

namespace fs = std::filesystem;
using namespace ukms;

using test::robot_of;

TEST_CASE("Learn TP pins the chosen turn of a multi-turn joint, and the path arrives on it") {
  Registry registry;
  registry.discover({.directories = {UKMS_PLUGIN_DIR}, .default_locations = false});
  auto made = gui::HeadlessShell::create(registry, 1280, 720);
  REQUIRE_MESSAGE(made, (made ? "" : made.error().message));
  gui::HeadlessShell& shell = **made;
  gui::Editor& editor = shell.editor();
  // Case study one with joint 6 limited to +-400 deg instead of +-180: two turns fit.
  const fs::path file =
      test::case_study_one_file("two_turns.yaml", "d: 200, a: 0, alpha: 0, min: -180, max: 180}",
                                "d: 200, a: 0, alpha: 0, min: -400, max: 400}");
  REQUIRE(editor.open(file));
  REQUIRE(shell.frames(2));
  const std::string robot_name =
      editor.document().cell().scene.name(*editor.document().cell().robot_node());
  editor.select(robot_name);

  // Joint 6 at +300 deg: Inverse seeds with the current joints, so each solution's
  // joint 6 comes on the turn nearest +300 deg.
  JointVector start = robot_of(editor).home();
  start[5] = deg_to_rad(300);
  REQUIRE(robot_of(editor).set_joints(start));
  REQUIRE(shell.click("menu.robot"));
  REQUIRE(shell.click("menu.robot.pendant"));
  REQUIRE(shell.frames(2));
  const char* p1[] = {"1399.5", "-650.25", "875.5", "-135", "0", "90"};
  for (int k = 0; k < 6; ++k) REQUIRE(shell.type_into("pendant.pose." + std::to_string(k), p1[k]));
  REQUIRE(shell.click("pendant.inverse"));
  REQUIRE(editor.pendant().ik.has_value());
  const IkResult shown = *editor.pendant().ik;
  REQUIRE(shown.solutions.size() == 8);

  // A solution whose joint 6 is on turn 1 (above 180 deg), where turn 0 is in range too.
  int chosen = -1;
  for (std::size_t k = 0; k < shown.solutions.size() && chosen < 0; ++k)
    if (shown.solutions[k].joints[5] > kPi &&
        shown.solutions[k].joints[5] - 2 * kPi >= deg_to_rad(-400))
      chosen = static_cast<int>(k);
  REQUIRE(chosen >= 0);
  const IkSolution taught = shown.solutions[std::size_t(chosen)];
  REQUIRE(shell.click("ik.solution." + std::to_string(chosen + 1)));
  REQUIRE(shell.click("pendant.learn"));
  const std::string learned =
      editor.document().cell().find_path(editor.current_path())->moves.back().target;

  // The target pins the configuration and the turns, and the file keeps them.
  REQUIRE(shell.click("menu.file"));
  REQUIRE(shell.click("menu.file.save"));
  auto saved = load_work_cell(file, registry);
  REQUIRE_MESSAGE(saved, (saved ? "" : saved.error().message));
  const auto* target =
      dynamic_cast<const TargetPoint*>(&saved->scene.object(*saved->scene.find(learned)));
  REQUIRE(target != nullptr);
  REQUIRE(target->pinned_configuration().has_value());
  CHECK(target->pinned_configuration()->same_branch(taught.configuration));
  REQUIRE(target->pinned_turns().size() == 6);
  CHECK(target->pinned_turns()[5] == 1);
  for (int j = 0; j < 5; ++j) CHECK(target->pinned_turns()[std::size_t(j)] == 0);

  // From home (joint 6 at 0, nearer turn 0 by 360 deg) a joint move into the target
  // arrives on the taught turn, and says which rule decided.
  Robot& robot = *as_robot(saved->scene.object(*saved->robot_node()));
  REQUIRE(robot.set_joints(robot.home()));
  Path path;
  path.name = "taught";
  path.robot = robot_name;
  PathMove move;
  move.target = learned;
  move.type = MoveType::joint;
  path.moves.push_back(move);
  saved->paths.push_back(path);
  auto solved = solve_path(*saved, saved->paths.back(), registry);
  REQUIRE_MESSAGE(solved, (solved ? "" : solved.error().message));
  REQUIRE(solved->complete());
  const TargetSolution& arrival = solved->targets.front();
  CHECK(arrival.rule == ChoiceRule::pinned_configuration);
  for (int j = 0; j < 6; ++j)
    CHECK(arrival.joints[j] == doctest::Approx(taught.joints[j]).epsilon(1e-9));
  CHECK(arrival.joints[5] > kPi);
}
