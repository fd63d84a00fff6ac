#include "ukms/motion/program_builder.hpp"

namespace ukms {

Expected<Program> make_program(const PathProblem& problem, const PathSolution& solution) {
  if (!solution.complete()) {
    std::string list;
    for (const Finding& f : solution.findings) {
      if (f.severity != Severity::error) continue;
      const std::string& target = problem.moves[static_cast<std::size_t>(f.segment)].target_name;
      list += "\n  move " + std::to_string(f.segment + 1) + " (to '" + target + "'): " + f.message;
    }
    return Error{"path '" + problem.path_name + "' cannot be exported: it does not run as programmed:" + list};
  }
  Program p{.name = problem.path_name, .robot_name = problem.robot_name, .chain = problem.chain};
  p.flange_T_tool = problem.chain.flange_T_tool();
  if (!problem.moves.empty()) {
    p.tool_number = problem.moves.front().tool;
    p.user_frame_number = problem.moves.front().user_frame;
  }
  for (std::size_t i = 0; i < problem.moves.size(); ++i) {
    const ResolvedMove& m = problem.moves[i];
    const TargetSolution& t = solution.targets[i];
    ProgramMove pm;
    pm.type = m.type;
    pm.target_name = m.target_name;
    pm.base_T_target = m.base_T_target;
    pm.joints = t.joints;
    pm.configuration = t.configuration;
    if (m.type == MoveType::circular) {
      pm.base_T_via = m.base_T_via;
      pm.via_joints = t.via_joints;
      pm.via_name = m.via_name;
    }
    pm.speed = m.speed;
    pm.zone_mm = m.zone_mm;
    pm.comment = m.comment;
    p.moves.push_back(std::move(pm));
  }
  return p;
}

}  // namespace ukms
