#pragma once
// The generic numeric IK solver ("numeric"): any serial DH chain of 1 to 12
// revolute or prismatic joints, with limits, base and tool (DESIGN.md section 3,
// issue 4). Local damped least-squares searches (local_search.hpp) from the seed,
// then from random starts within the limits until a solution is found (nearest
// mode) or the budget ends (all mode).
//
// Budgets: IkOptions::max_iterations per search, max_restarts searches after the
// first, time_budget_s of wall clock per call (+infinity: none). With an infinite
// time budget the result depends on the inputs and random_seed alone; each call
// has its own generator, so one solver object serves many threads.
//
// Targets: the full pose; with position_only the position alone (the message says
// the orientation was not matched). A chain of fewer than six joints without
// position_only is solved in the weighted sense (IkOptions::orientation_weight_mm):
// ok when the whole pose is matched, else no_convergence, the closest pose found in
// IkResult::best_joints and a message saying what it could not match.
//
// Failure: no_convergence with the best residual (IkResult::best_*), the budget
// that ended the search and the number of searches in the message; invalid_input
// for options out of range (the message names the field).

#include "ukms/solve/ik_solver.hpp"

namespace ukms::numeric {

class NumericSolver final : public IkSolver {
 private:
  std::string_view do_id() const override { return "numeric"; }
  std::string_view do_label() const override {
    return "Numeric (damped least squares, any serial chain)";
  }
  SolverKind do_kind() const override { return SolverKind::numeric; }
  Support do_supports(const Chain& chain) const override;
  IkResult do_solve(const Chain& chain, const Pose& base_T_tool,
                    const IkOptions& options) const override;
};

}  // namespace ukms::numeric
