#pragma once
// The distinct solutions that restarts collect in "all" mode. A solution is new
// when it is farther than IkOptions::distinct_solution_distance (weighted joint
// distance, whole turns of revolute joints removed) from every one found, or has
// another configuration (A, E, W) than a not-quite-identical neighbour.

#include <vector>

#include "ukms/kinematics/chain.hpp"
#include "ukms/kinematics/configuration.hpp"
#include "ukms/solve/ik_options.hpp"

namespace ukms::numeric {

class SolutionSet {
 public:
  SolutionSet(const Chain& chain, const IkOptions& options);

  /// Adds q unless it repeats a solution already held; true when added.
  bool add(const JointVector& q);
  int size() const { return static_cast<int>(entries_.size()); }

  struct Entry {
    JointVector q;
    Configuration configuration;
  };
  /// Thesis order of the configurations where they are defined, then by distance
  /// to `reference` (the seed, or zero).
  std::vector<Entry> sorted(const JointVector& reference) const;

  /// Weighted joint distance with whole turns of revolute joints removed.
  double turn_free_distance(const JointVector& a, const JointVector& b) const;
  /// The largest joint difference, whole turns of revolute joints removed.
  double turn_free_gap(const JointVector& a, const JointVector& b) const;

 private:
  const Chain& chain_;
  const IkOptions& options_;
  bool labelled_ = false;
  std::vector<Entry> entries_;
};

}  // namespace ukms::numeric
