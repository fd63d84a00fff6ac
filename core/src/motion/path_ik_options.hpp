#pragma once
// Private to core/motion: the solver options of every inverse-kinematics call the
// path solver makes. No wall-clock cap: with one, an iterative solver stops earlier
// on a busy machine, so `ukms path` and a later `ukms export` of the same cell could
// choose different solutions or find a move unreachable. The iteration and restart
// budgets bound the work instead, and the result depends on the inputs alone.

#include <limits>

#include "ukms/solve/ik_options.hpp"

namespace ukms::detail {

/// Restarts of one tracking step (nearest mode on the seed's branch). A step starts
/// next to its answer, so the search from the seed converges at once where the
/// motion continues; a few restarts near the seed serve the steps beside a
/// singularity, and a step with no continuation gives up after them.
inline constexpr int kTrackingRestarts = 32;

inline IkOptions path_ik_options(IkOptions::Mode mode) {
  IkOptions o;
  o.mode = mode;
  o.time_budget_s = std::numeric_limits<double>::infinity();
  return o;
}

}  // namespace ukms::detail
