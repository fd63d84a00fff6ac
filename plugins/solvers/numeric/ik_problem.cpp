#include "ik_problem.hpp"

#include <cmath>

namespace ukms::numeric {

double IkProblem::place_in_limits(int i, double q) const {
  const ProblemJoint& j = joints[static_cast<std::size_t>(i)];
  if (q >= j.min && q <= j.max) return q;
  if (j.revolute) {
    // The turn of q nearest the middle of the range, if it fits.
    const double middle = 0.5 * (j.min + j.max);
    const double turned = q + 2.0 * kPi * std::round((middle - q) / (2.0 * kPi));
    if (turned >= j.min && turned <= j.max) return turned;
    for (double shift : {-2.0 * kPi, 2.0 * kPi})
      if (turned + shift >= j.min && turned + shift <= j.max) return turned + shift;
  }
  return q < j.min ? j.min : j.max;
}

double chain_length_scale(const Chain& chain) {
  double sum = chain.flange_T_tool().translation().norm();
  for (const DhRow& r : chain.rows()) {
    sum += std::abs(r.a) + std::abs(r.d);
    if (r.type == JointType::prismatic) sum += std::max(std::abs(r.min), std::abs(r.max));
  }
  return std::max(sum, 1.0);
}

Expected<bool> check_iterative_options(const Chain& chain, const IkOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.position_tolerance_mm))
    return Error{"position_tolerance_mm must be a positive number (mm), got " +
                 std::to_string(o.position_tolerance_mm)};
  if (!positive(o.orientation_tolerance_rad))
    return Error{"orientation_tolerance_rad must be a positive number (rad), got " +
                 std::to_string(o.orientation_tolerance_rad)};
  if (std::isnan(o.time_budget_s) || o.time_budget_s <= 0.0)
    return Error{"time_budget_s must be positive (s; +infinity for no wall-clock cap), got " +
                 std::to_string(o.time_budget_s)};
  if (o.max_iterations < 1)
    return Error{"max_iterations must be at least 1, got " + std::to_string(o.max_iterations)};
  if (o.max_restarts < 0)
    return Error{"max_restarts must not be negative, got " + std::to_string(o.max_restarts)};
  if (o.max_solutions < 1)
    return Error{"max_solutions must be at least 1, got " + std::to_string(o.max_solutions)};
  if (!std::isfinite(o.orientation_weight_mm) || o.orientation_weight_mm < 0.0)
    return Error{"orientation_weight_mm must be 0 (automatic) or a positive number of mm"};
  if (!std::isfinite(o.distinct_solution_distance) || o.distinct_solution_distance < 0.0)
    return Error{"distinct_solution_distance must be a non-negative number"};
  if (!o.joint_weights.empty()) {
    if (o.joint_weights.size() != static_cast<std::size_t>(chain.dof()))
      return Error{"joint_weights has " + std::to_string(o.joint_weights.size()) +
                   " entries for a chain of " + std::to_string(chain.dof()) + " joints"};
    for (std::size_t i = 0; i < o.joint_weights.size(); ++i)
      if (!std::isfinite(o.joint_weights[i]) || o.joint_weights[i] < 0.0)
        return Error{"joint_weights[" + std::to_string(i) + "] must be a non-negative number"};
  }
  return true;
}

IkProblem make_problem(const Chain& chain, const Pose& base_T_tool, const IkOptions& options,
                       bool position_only) {
  IkProblem p;
  p.chain = &chain;
  p.dof = chain.dof();
  p.length_scale = options.orientation_weight_mm > 0.0 ? options.orientation_weight_mm
                                                       : chain_length_scale(chain);
  for (int i = 0; i < p.dof; ++i) {
    const DhRow& r = chain.row(i);
    ProblemJoint& j = p.joints[static_cast<std::size_t>(i)];
    j.revolute = r.type == JointType::revolute;
    j.min = r.min;
    j.max = r.max;
    j.step_scale = j.revolute ? 1.0 : p.length_scale;
  }
  p.target_R = base_T_tool.linear();
  p.target_p = base_T_tool.translation();
  p.orientation_weight = position_only ? 0.0 : 1.0;
  p.position_tolerance_mm = options.position_tolerance_mm;
  p.orientation_tolerance_rad = options.orientation_tolerance_rad;
  return p;
}

}  // namespace ukms::numeric
