#pragma once
// Solving and simulating a path (thesis 4.2.6, 5.3.4 and future work 6.3 items 1 and
// 2): one solution per target, interpolation of every move, findings, timing.
//
// Solution choice per target: a configuration pinned on the target (A, E, W, turn
// numbers) wins (the nearest solution that matches it); otherwise the solution nearest the previous
// target's joints (weighted joint distance) among those within the limits, a singular
// one giving way to a regular one of the same arm/elbow branch (solution_choice.hpp);
// the first target starts from the robot's current joints. Linear and circular moves
// arrive where the tracked motion arrives (branch continuity). Every choice says
// which rule decided (TargetSolution::rule, explanation).
//
// Branch continuity is judged by the signed singularity measures (singularity.hpp),
// not by the thesis' A/E/W indicators alone: W = sign(s . y5) follows theta6 and can
// flip on a perfectly continuous motion; such flips are reported as indicator_change
// (info). Crossing a singularity, a joint limit, an unreachable stretch or a branch
// jump stops the move (error findings); the robot stops there, so the cycle time and
// the trajectory end at the start of the first move that cannot run.
//
// Interpolation: joint moves are synchronised (all joints start and stop together,
// straight in joint space) with a trapezoidal profile whose limits are each joint's
// maximum speed (scaled by the move's speed percent) and acceleration. Linear and
// circular moves solve the inverse kinematics at every step (nearest to the
// previous step), refine steps where joints jump, and time the path parameter with
// the programmed TCP speed and the Cartesian acceleration, slowed wherever a joint
// would exceed its maximum speed.
//
// Zones: a zone on a move's target lets the next move start before this one ends,
// while the tool is inside the zone on both and for at most the shorter of this one's
// braking and the next one's start; the two motions add up in joint space meanwhile, so
// the robot rounds the corner without stopping and the joints keep about their speeds.
// Any pair of joint, linear and circular moves blends: a linear move is straight
// outside the zones at its ends. The blended corner is checked on its own
// (core/src/motion/corner_check.hpp): the overlap is shortened where the joint speeds
// would add up past a joint's maximum, and a joint that the corner takes past its
// range stops the path before the next move (joint_limit, an error). The corner is a
// joint-space blend, so a singularity inside it is not a finding.

#include <vector>

#include "ukms/motion/path_problem.hpp"
#include "ukms/motion/path_solution.hpp"

namespace ukms {

struct PathOptions {
  /// Largest step of the tool centre point (mm) and of its rotation (rad) between
  /// tracked samples of a Cartesian move.
  double max_step_mm = 1.0;
  double max_step_rad = deg_to_rad(0.5);
  /// Tracking: a step where a joint changes by more than this (rad/mm) is halved,
  /// down to max_refinement_depth times; a jump that stays is a branch change.
  double max_joint_step = deg_to_rad(5.0);
  int max_refinement_depth = 16;
  /// Pose error (mm) a tracked sample may have before it counts as unreachable.
  double position_tolerance_mm = 1e-3;
  /// Weights of the joint distance used for the nearest rule; empty: all 1.
  std::vector<double> joint_weights;
  /// Cartesian limits of linear and circular moves (the TCP speed is the move's).
  double tcp_acceleration_mm_s2 = 2000.0;
  double orientation_speed_rad_s = deg_to_rad(180.0);
  double orientation_acceleration_rad_s2 = deg_to_rad(720.0);
  /// "Approached" thresholds: |wrist| and |elbow| measures below sin(angle), and the
  /// shoulder measure below this many mm (see singularity.hpp).
  double wrist_approach_rad = deg_to_rad(5.0);
  double elbow_approach_rad = deg_to_rad(5.0);
  double shoulder_approach_mm = 50.0;
  /// Output trajectory step (s); 0: no trajectory (the segments still hold the motion).
  double trajectory_step_s = 0.0;
};

/// Solves and simulates the path. Never fails: what cannot run is reported as
/// findings (and the solution's complete() is false).
PathSolution solve_path(const PathProblem& problem, const PathOptions& options = {});

}  // namespace ukms
