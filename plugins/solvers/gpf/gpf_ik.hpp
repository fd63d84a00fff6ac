#pragma once
// The GPF inverse kinematics itself (thesis section 3.2, re-derived; the OCR of
// eq. 3.3 to 3.9 is garbled): wrist centre, joint 1 with the shoulder offset
// d2 + K2 d3, the planar arm for joints 2 and 3, the spherical wrist for 4 to 6.
// Plain numbers in and out, no allocation: the plugin wraps it into an IkSolver,
// benchmarks call it directly.

#include <cstdint>

#include "gpf_model.hpp"

namespace ukms::gpf {

/// One of the eight solutions. Joint values q (rad; DH theta = offset + q), each in
/// (-pi, pi]. `flags` are ukms::IkFlag bits (singularities only).
struct GpfSolution {
  double q[6] = {0, 0, 0, 0, 0, 0};
  std::uint32_t flags = 0;
  bool valid = false;  ///< false: its arm branch cannot reach the wrist centre (q then unspecified)
};

/// Why an arm branch cannot reach.
enum class ReachLimit : std::uint8_t {
  none,
  too_far,          ///< beyond the stretched arm
  too_near,         ///< inside the folded arm's reach
  inside_shoulder,  ///< nearer the joint-1 axis than the shoulder offset |d2 + K2 d3|
};

struct GpfSolutions {
  /// Index i holds the solution with the indicators Configuration::from_thesis_index(i)
  /// (thesis order +++, +-+, -++, --+, ++-, +--, -+-, ---).
  GpfSolution solution[8];
  /// Per arm branch (0: A = +1, 1: A = -1): what stops it and by how much (mm).
  ReachLimit limit[2] = {ReachLimit::none, ReachLimit::none};
  double out_of_reach_mm[2] = {0, 0};
  int count = 0;  ///< number of valid solutions
};

/// Joint values (rad) kept where a joint is free: q1 with the wrist centre on the
/// joint-1 axis, q4 at a wrist singularity.
struct GpfSeed {
  double q1 = 0.0;
  double q4 = 0.0;
};

/// Thresholds, all relative: a singularity is flagged when the arm is within
/// kSingularFlag (a sine, or a length over the arm's size) of it.
inline constexpr double kSingularFlag = 1e-6;

/// Solves for the tool pose `base_T_tool` (DH frame 0, mm). A wrist centre out of
/// reach by at most `reach_tolerance_mm` is pulled onto the boundary (the arm
/// stretched or folded, flagged elbow_singular). Never produces NaN: an input with
/// NaN gives no valid solution (callers check inputs first).
void solve(const GpfModel& model, const Pose& base_T_tool, const GpfSeed& seed,
           double reach_tolerance_mm, GpfSolutions& out);

/// What the nearest solution is measured against, as the core's nearest choice measures it
/// (IkSolver::solve with IkOptions::Mode::nearest): the seed (joint values, rad, |s| well
/// below 1e15), the weights of the joint distance (each >= 0) and the joint limits (rad).
struct NearestQuery {
  double seed[6] = {0, 0, 0, 0, 0, 0};
  double weight[6] = {1, 1, 1, 1, 1, 1};
  double lower[6] = {0, 0, 0, 0, 0, 0};
  double upper[6] = {0, 0, 0, 0, 0, 0};
};

/// The one solution the core's nearest choice would pick among the eight of solve(), found
/// by opening only the branches that can hold it: joint 1 nearest the seed first, then the
/// elbow, then the wrist; a branch is skipped when the joints it fixes are already farther
/// from the seed than the best solution found (distances as the core measures them: each
/// joint turned into its limits nearest the seed; a joint with no turn within its limits
/// rules its branch out, as the core prefers solutions within limits). Returns true when
/// that is proven: `out` then holds that solution alone (bit-identical to solve()'s entry
/// at the same index), or none when solve() finds none, with the same reach limits as
/// solve(). Returns false (out unspecified) when no bound can prove it: two solutions at
/// nearly the same distance (an elbow or wrist singularity), or no solution within limits.
/// Call solve() then.
bool solve_nearest(const GpfModel& model, const Pose& base_T_tool, const GpfSeed& seed,
                   const NearestQuery& query, double reach_tolerance_mm, GpfSolutions& out);

}  // namespace ukms::gpf
