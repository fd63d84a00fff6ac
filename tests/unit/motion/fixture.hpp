#pragma once
// A work cell with the planar arm, a registry that provides its solver, and helpers
// to build paths.

#include "planar_arm.hpp"
#include "ukms/io/cell_path.hpp"

namespace ukms::test {

struct PlanarCell {
  Registry registry;
  WorkCell cell;
  NodeId robot = 0;

  explicit PlanarCell(Chain chain = planar_chain()) {
    registry.add_builtin("test.planar", &register_planar);
    robot = *cell.scene.add(std::make_unique<PlanarRobot>(std::move(chain)), "arm");
  }
  Robot& arm() { return *as_robot(cell.scene.object(robot)); }
  void set_joints_deg(double q1, double q2, double q3) {
    JointVector q(3);
    q << deg_to_rad(q1), deg_to_rad(q2), deg_to_rad(q3);
    REQUIRE(arm().set_joints(q));
  }
  void target(const std::string& name, const Pose& pose) { add_target(cell, robot, name, pose); }
  Path& path(std::initializer_list<std::pair<std::string, MoveType>> moves, double speed = 100.0) {
    Path p;
    p.name = "main";
    p.robot = "arm";
    for (const auto& [target, type] : moves) {
      PathMove m;
      m.target = target;
      m.type = type;
      m.speed = speed;
      p.moves.push_back(m);
    }
    cell.paths.push_back(p);
    return cell.paths.back();
  }
  PathSolution solve(const Path& p, const PathOptions& options = {}) {
    Expected<PathSolution> s = solve_path(cell, p, registry, options);
    REQUIRE_MESSAGE(s.has_value(), (s ? std::string() : s.error().message));
    return std::move(*s);
  }
};

inline const Finding* find_kind(const PathSolution& s, FindingKind kind) {
  for (const Finding& f : s.findings)
    if (f.kind == kind) return &f;
  return nullptr;
}

}  // namespace ukms::test
