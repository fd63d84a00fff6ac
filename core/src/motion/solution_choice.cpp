#include "ukms/motion/solution_choice.hpp"

#include <algorithm>
#include <cstdio>

namespace ukms {
namespace {

constexpr std::uint32_t kSingularFlags = kWristSingular | kShoulderSingular | kElbowSingular;

std::string describe_distance(const Chain& chain, double d) {
  char buf[64];
  // The distance mixes joints; show it in degrees when every joint is revolute.
  bool revolute = true;
  for (const DhRow& r : chain.rows()) revolute = revolute && r.type == JointType::revolute;
  if (revolute) std::snprintf(buf, sizeof buf, "%.3f deg", rad_to_deg(d));
  else std::snprintf(buf, sizeof buf, "%.4g", d);
  return buf;
}

std::string joint_names(const std::vector<int>& joints) {
  std::string s;
  for (int j : joints) s += (s.empty() ? "joint " : ", ") + std::to_string(j + 1);
  return s;
}

}  // namespace

std::string_view to_string(ChoiceRule r) {
  switch (r) {
    case ChoiceRule::pinned_configuration: return "pinned_configuration";
    case ChoiceRule::nearest_previous: return "nearest_previous";
    case ChoiceRule::nearest_current: return "nearest_current";
    case ChoiceRule::path_continuity: return "path_continuity";
    case ChoiceRule::none: return "none";
  }
  return "?";
}

bool matches_pin(const Configuration& c, const Configuration& pin) {
  return (pin.arm == 0 || pin.arm == c.arm) && (pin.elbow == 0 || pin.elbow == c.elbow) &&
         (pin.wrist == 0 || pin.wrist == c.wrist);
}

SolutionChoice choose_solution(const IkSolver& solver, const Chain& chain, const Pose& base_T_target,
                               const JointVector& reference, bool first_target,
                               const std::optional<Configuration>& pin,
                               const std::vector<double>& joint_weights) {
  IkOptions options;
  options.mode = IkOptions::Mode::all;
  options.seed = reference;  // also picks each joint's turn nearest the reference
  options.joint_weights = joint_weights;
  const IkResult result = solver.solve(chain, base_T_target, options);

  SolutionChoice choice;
  choice.solutions = static_cast<int>(result.solutions.size());
  std::vector<const IkSolution*> within;
  std::vector<int> outside_joints;
  for (const IkSolution& s : result.solutions) {
    if (s.flags & kOutsideLimits) {
      for (int j : s.joints_outside_limits)
        if (std::find(outside_joints.begin(), outside_joints.end(), j) == outside_joints.end())
          outside_joints.push_back(j);
    } else {
      within.push_back(&s);
    }
  }
  std::sort(outside_joints.begin(), outside_joints.end());
  choice.solutions_within_limits = static_cast<int>(within.size());

  if (within.empty()) {
    choice.failure = FindingKind::unreachable;
    if (result.solutions.empty())
      choice.explanation = "no solution: " + (result.message.empty() ? std::string(to_string(result.status))
                                                                      : result.message);
    else
      choice.explanation = "all " + std::to_string(result.solutions.size()) +
                           " solutions are outside the joint limits (" + joint_names(outside_joints) + ")";
    return choice;
  }

  auto distance = [&](const IkSolution* s) { return joint_distance(s->joints, reference, joint_weights); };
  auto nearest = [&](const std::vector<const IkSolution*>& candidates) {
    const IkSolution* best = candidates.front();  // callers pass a non-empty list
    for (const IkSolution* s : candidates)
      if (distance(s) < distance(best)) best = s;
    return best;
  };
  const std::string counts = std::to_string(within.size()) + " of " + std::to_string(result.solutions.size()) +
                             " solutions within the joint limits";
  const std::string from = first_target ? "the robot's current joints" : "the previous target's joints";

  if (pin) {
    std::vector<const IkSolution*> matching;
    for (const IkSolution* s : within)
      if (matches_pin(s->configuration, *pin)) matching.push_back(s);
    if (matching.empty()) {
      std::string available;
      for (const IkSolution* s : within) available += (available.empty() ? "" : "; ") + to_string(s->configuration);
      choice.failure = FindingKind::pinned_configuration;
      choice.explanation = "no solution within the joint limits has the pinned configuration " +
                           to_string(*pin) + " (available: " + available + ")";
      return choice;
    }
    const IkSolution* best = nearest(matching);
    choice.found = true;
    choice.solution = *best;
    choice.rule = ChoiceRule::pinned_configuration;
    choice.explanation = "pinned configuration " + to_string(*pin) + ": " +
                         std::to_string(matching.size()) + " matching of " + counts + "; nearest to " + from +
                         " (distance " + describe_distance(chain, distance(best)) + ")";
    return choice;
  }

  std::vector<const IkSolution*> regular;
  for (const IkSolution* s : within)
    if ((s->flags & kSingularFlags) == 0) regular.push_back(s);
  const bool all_singular = regular.empty();
  const IkSolution* best = nearest(all_singular ? within : regular);
  choice.found = true;
  choice.solution = *best;
  choice.rule = first_target ? ChoiceRule::nearest_current : ChoiceRule::nearest_previous;
  std::string note;
  if (all_singular) {
    std::string names;
    for (const std::string& n : flag_names(best->flags & kSingularFlags)) names += (names.empty() ? "" : ", ") + n;
    note = "; every one is singular (" + names + ")";
  } else if (regular.size() < within.size()) {
    note = ", " + std::to_string(within.size() - regular.size()) + " singular left out";
  }
  choice.explanation = "nearest to " + from + " (distance " + describe_distance(chain, distance(best)) +
                       ") among " + counts + note;
  return choice;
}

}  // namespace ukms
