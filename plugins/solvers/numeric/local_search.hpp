#pragma once
// One local search: damped least squares (Levenberg-Marquardt) from one start,
// with Sugihara's damping (T-RO 27(5), 2011): lambda = c E(q) + w, E = 1/2 e^T W e
// (position error over the length scale, orientation error in rad), so the step is
// Newton-like as the error vanishes and stays bounded when the target is out of
// reach. The small floor w adapts: it shrinks after a step that lowered E and grows
// after one that did not (that step is rejected). A search that stops making
// progress ends early ("stalled") so the caller can restart elsewhere.
//
// Joint limits hold at every iterate: a joint at its limit that the step pushes
// outwards is frozen and the step is recomputed with the others (the error is
// redistributed, not clipped away); a step that would carry another joint past its
// limit is shortened as a whole so it stops there. A revolute joint that leaves its
// range is first moved by whole turns (2 pi) when an equivalent angle fits, unless
// the search tracks a seed (LimitRule::stop).

#include <chrono>

#include "ik_problem.hpp"

namespace ukms::numeric {

/// The wall-clock end of a solve call; `unlimited` when the budget is infinite.
struct Deadline {
  std::chrono::steady_clock::time_point end{};
  bool unlimited = true;
  bool passed() const { return !unlimited && std::chrono::steady_clock::now() >= end; }
};

enum class SearchEnd {
  converged,        ///< pose within the tolerances
  stalled,          ///< a local minimum or a limit: a restart is the better use of time
  iteration_limit,  ///< max_iterations reached
  deadline,         ///< the call's time budget ran out
};

/// What a revolute joint does at a limit it could pass by a whole turn.
enum class LimitRule {
  turn,  ///< continue one turn away (-180 deg after +180 deg): any solution is welcome
  stop,  ///< stop there: tracking a seed, the solution must be reached without a jump
};

struct SearchResult {
  JointVector q;  ///< the last iterate, within the limits, finite
  SearchEnd end = SearchEnd::stalled;
  int iterations = 0;  ///< forward-kinematics evaluations (one per iteration)
  double position_error_mm = 0.0;
  double orientation_error_rad = 0.0;  ///< 0 when the problem is position-only
  double cost = 0.0;                   ///< E at q (normalised units)
};

/// Searches from `start` (placed into the limits first). Never returns NaN: a
/// non-finite step ends the search at the last finite iterate.
SearchResult local_search(const IkProblem& problem, const JointVector& start, int max_iterations,
                          const Deadline& deadline, LimitRule limits = LimitRule::turn);

}  // namespace ukms::numeric
