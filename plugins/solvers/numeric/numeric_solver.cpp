#include "numeric_solver.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "ik_problem.hpp"
#include "local_search.hpp"
#include "random.hpp"
#include "solution_set.hpp"
#include "ukms/kinematics/forward.hpp"

namespace ukms::numeric {
namespace {

// After a failed search from the seed, this many restarts stay near it (within
// kNearSeedSpread) before the search spreads over the whole joint space.
constexpr int kNearSeedRestarts = 2;
constexpr double kNearSeedSpread = 0.1;  // rad; prismatic joints: this share of the range
// Weighted mode (no exact solution exists in general): stop after this many
// searches in a row that did not improve the best pose error.
constexpr int kWeightedPatience = 16;
// Singularity flags: sine of the angle between the axes of joints 4 and 6, and the
// wrist centre's distance from the axis of joint 1 (mm).
constexpr double kWristParallel = 1e-6;
constexpr double kShoulderDistanceMm = 1e-6;

std::string format(const char* fmt, double a, double b = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, fmt, a, b);
  return buffer;
}

Deadline make_deadline(double budget_s) {
  Deadline d;
  if (std::isinf(budget_s)) return d;
  d.unlimited = false;
  d.end = std::chrono::steady_clock::now() +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(std::min(budget_s, 1e6)));
  return d;
}

// Where searches start: the seed, a few near it, then uniform within the limits.
class StartPoints {
 public:
  StartPoints(const IkProblem& p, const std::optional<JointVector>& seed, std::uint64_t random_seed)
      : p_(p), seed_(seed), rng_(random_seed) {}

  JointVector first() const {
    if (seed_) return *seed_;
    JointVector q(p_.dof);
    for (int i = 0; i < p_.dof; ++i) q[i] = p_.place_in_limits(i, 0.0);
    return q;
  }

  JointVector restart(int restart_index, bool near_seed_only) {
    JointVector q(p_.dof);
    const bool near = seed_ && (near_seed_only || restart_index <= kNearSeedRestarts);
    for (int i = 0; i < p_.dof; ++i) {
      const ProblemJoint& j = p_.joints[static_cast<std::size_t>(i)];
      if (near) {
        const double spread = j.revolute ? kNearSeedSpread : kNearSeedSpread * (j.max - j.min);
        q[i] = p_.place_in_limits(i, (*seed_)[i] + rng_.uniform(-spread, spread));
        continue;
      }
      double lo = j.min, hi = j.max;
      if (j.revolute && hi - lo > 2.0 * kPi) {
        // One turn is enough: the same angles one turn away are the same pose.
        const double centre = p_.place_in_limits(i, 0.0);
        lo = std::max(lo, centre - kPi);
        hi = std::min(hi, centre + kPi);
      }
      q[i] = rng_.uniform(lo, hi);
    }
    return q;
  }

 private:
  const IkProblem& p_;
  const std::optional<JointVector>& seed_;
  Random rng_;
};

std::uint32_t singularity_flags(const Chain& chain, const JointVector& q, const Configuration& c) {
  if (!has_arm_elbow_wrist(chain)) return 0;
  std::vector<Pose> frames;
  link_frames(chain, q, frames);
  std::uint32_t flags = 0;
  // Joint i's axis is z of frame i-1: joints 4 and 6 are z3 and z5.
  if (frames[3].linear().col(2).cross(frames[5].linear().col(2)).norm() < kWristParallel)
    flags |= kWristSingular;
  const Vector3 wc = frames[4].translation();
  if (Vector3(wc.x(), wc.y(), 0.0).norm() < kShoulderDistanceMm || c.arm == 0) flags |= kShoulderSingular;
  if (c.elbow == 0) flags |= kElbowSingular;
  return flags;
}

IkSolution make_solution(const Chain& chain, const JointVector& q) {
  IkSolution s;
  s.joints = q;
  if (has_arm_elbow_wrist(chain)) {
    s.configuration = configuration(chain, q);
    s.flags = singularity_flags(chain, q, s.configuration);
  }
  return s;
}

bool leaves_branch(const std::optional<Configuration>& seed_branch, const Chain& chain,
                   const JointVector& q) {
  if (!seed_branch) return false;
  const Configuration c = configuration(chain, q);
  auto differs = [](int a, int b) { return a != 0 && b != 0 && a != b; };
  return differs(seed_branch->arm, c.arm) || differs(seed_branch->elbow, c.elbow) ||
         differs(seed_branch->wrist, c.wrist);
}

}  // namespace

Support NumericSolver::do_supports(const Chain& chain) const {
  // Chain::create guarantees 1 to kMaxJoints rows of finite numbers.
  if (chain.dof() < 1 || chain.dof() > kMaxJoints)
    return Support::refused("the chain has " + std::to_string(chain.dof()) + " joints (1 to " +
                            std::to_string(kMaxJoints) + " are supported)");
  return Support::supported();
}

IkResult NumericSolver::do_solve(const Chain& chain, const Pose& base_T_tool,
                                 const IkOptions& options) const {
  IkResult result;
  if (Expected<bool> ok = check_iterative_options(chain, options); !ok) {
    result.status = IkStatus::invalid_input;
    result.message = ok.error().message;
    return result;
  }
  const bool position_only = options.position_only;
  const bool weighted = !position_only && chain.dof() < 6;
  const bool nearest = options.mode == IkOptions::Mode::nearest;
  const bool stay = nearest && options.stay_on_seed_branch && options.seed.has_value();

  const IkProblem problem = make_problem(chain, base_T_tool, options, position_only);
  const Deadline deadline = make_deadline(options.time_budget_s);
  StartPoints starts(problem, options.seed, options.random_seed);
  std::optional<Configuration> seed_branch;
  if (stay && has_arm_elbow_wrist(chain)) seed_branch = configuration(chain, *options.seed);

  SolutionSet found(chain, options);
  std::optional<JointVector> nearest_solution;
  SearchResult best;
  best.cost = std::numeric_limits<double>::infinity();
  int searches = 0, without_improvement = 0, branch_jumps = 0;
  bool out_of_time = false;
  while (true) {
    if (searches > 0 && searches > options.max_restarts) break;
    if (searches > 0 && deadline.passed()) {
      out_of_time = true;
      break;
    }
    const JointVector start = searches == 0 ? starts.first() : starts.restart(searches, stay);
    const SearchResult r = local_search(problem, start, options.max_iterations, deadline);
    ++searches;
    result.iterations += r.iterations;
    if (r.cost < best.cost * (1.0 - 1e-9)) {
      best = r;
      without_improvement = 0;
    } else {
      ++without_improvement;
    }
    if (r.end == SearchEnd::converged) {
      if (leaves_branch(seed_branch, chain, r.q)) {
        ++branch_jumps;
      } else if (nearest) {
        nearest_solution = r.q;
        break;
      } else {
        found.add(r.q);
        if (found.size() >= options.max_solutions) break;
      }
    }
    if (r.end == SearchEnd::deadline) {
      out_of_time = true;
      break;
    }
    if (weighted && without_improvement >= kWeightedPatience) break;
  }
  result.restarts = searches - 1;
  result.best_position_error_mm = best.position_error_mm;
  result.best_orientation_error_rad = best.orientation_error_rad;

  if (nearest_solution) {
    result.solutions.push_back(make_solution(chain, *nearest_solution));
  } else {
    const JointVector reference = options.seed ? *options.seed : starts.first();
    for (const SolutionSet::Entry& e : found.sorted(reference)) {
      IkSolution s = make_solution(chain, e.q);
      s.configuration = e.configuration;
      result.solutions.push_back(std::move(s));
    }
  }

  if (!result.solutions.empty()) {
    result.status = IkStatus::ok;
    if (position_only)
      result.message = "position only: the orientation is not matched" +
                       format(" (the best search ends %.6g rad from the target orientation)",
                              pose_distance(forward_kinematics(chain, result.solutions.front().joints),
                                            base_T_tool)
                                  .orientation_rad);
    else if (!nearest)
      result.message = std::to_string(result.solutions.size()) + " distinct solutions from " +
                       std::to_string(searches) + " searches";
    return result;
  }

  result.status = IkStatus::no_convergence;
  const std::string budget = out_of_time ? "the time budget ran out"
                                         : "the restart budget ran out";
  const std::string searched = " after " + std::to_string(searches) + " searches (" +
                               std::to_string(result.iterations) + " iterations; " + budget + ")";
  if (weighted) {
    // The closest pose is the answer a caller of the weighted mode wants to see.
    result.solutions.push_back(make_solution(chain, best.q));
    result.message = "a " + std::to_string(chain.dof()) +
                     "-joint chain cannot match every 6D pose: the closest pose found is " +
                     format("%.6g mm and %.6g rad", best.position_error_mm, best.orientation_error_rad) +
                     " from the target (set position_only to match the position alone)";
  } else if (branch_jumps > 0) {
    result.message = "no solution on the seed's branch" + searched + "; " +
                     std::to_string(branch_jumps) + " solutions on other branches were dropped";
  } else {
    result.message = "no solution within the tolerances" + searched + "; best pose error " +
                     format("%.6g mm", best.position_error_mm) +
                     (position_only ? std::string() : format(" and %.6g rad", best.orientation_error_rad));
  }
  return result;
}

}  // namespace ukms::numeric
