#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ukms/kinematics/joint_vector.hpp"

namespace ukms {

/// What a caller asks of a solver. Analytic solvers ignore the iterative settings.
struct IkOptions {
  enum class Mode {
    all,      ///< every solution the solver finds (analytic: all eight, thesis order)
    nearest,  ///< only the solution nearest the seed: by weighted joint distance where the
              ///< solver enumerates (GPF); an iterative solver returns the one its search
              ///< from the seed reaches, the seed's branch, which the weights do not steer
  };
  Mode mode = Mode::all;
  /// Joint values (rad or mm) to stay near: keeps a free joint at a singularity,
  /// picks the nearest solution, starts an iteration.
  std::optional<JointVector> seed;
  /// Per joint weights of the joint distance; empty: all 1.
  std::vector<double> joint_weights;
  /// Sort solutions by distance to the seed (needs a seed).
  bool sort_by_seed_distance = false;
  /// Drop solutions with a joint outside its limits (else they are flagged).
  bool within_limits_only = false;
  /// Return every equivalent turn (q + k 2 pi within the limits) of each solution.
  bool all_turns = false;
  /// Recompute every solution's pose error and configuration from FK (one FK and one
  /// configuration each). Path tracking may turn it off once a solver is trusted.
  bool verify = true;

  // Iterative solvers.
  double position_tolerance_mm = 1e-3;
  double orientation_tolerance_rad = 1e-6;
  /// Wall-clock cap per call (s); +infinity: none, so only the iteration and restart
  /// budgets end the search and the result depends on random_seed alone.
  double time_budget_s = 0.005;
  int max_iterations = 100;  ///< per attempt
  int max_restarts = 1000;
  std::uint64_t random_seed = 1;
  /// Chains with fewer than six joints: match position only.
  bool position_only = false;
  /// Nearest mode: do not restart away from the seed (path tracking).
  bool stay_on_seed_branch = false;
  /// Iterative solvers: how many mm of position error weigh as much as 1 rad of
  /// orientation error (the weighted mode of chains with fewer than six joints, and
  /// the scaling of every iteration). 0: the chain's own size (sum of |a| and |d|).
  double orientation_weight_mm = 0.0;
  /// All mode of iterative solvers: two solutions closer than this weighted joint
  /// distance (rad or mm, whole turns removed) are the same solution.
  double distinct_solution_distance = 1e-3;
  /// All mode of iterative solvers: stop once this many distinct solutions are found
  /// (redundant chains have infinitely many).
  int max_solutions = 64;
};

}  // namespace ukms
