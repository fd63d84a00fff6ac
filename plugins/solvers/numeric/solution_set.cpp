#include "solution_set.hpp"

#include <algorithm>
#include <cmath>

#include "ukms/solve/ik_solver.hpp"

namespace ukms::numeric {
namespace {
// Closer than this (rad or mm) two solutions are one even if their labels differ:
// labels flip on singular poses.
constexpr double kSamePoint = 1e-6;
}  // namespace

SolutionSet::SolutionSet(const Chain& chain, const IkOptions& options)
    : chain_(chain), options_(options), labelled_(has_arm_elbow_wrist(chain)) {}

double SolutionSet::turn_free_distance(const JointVector& a, const JointVector& b) const {
  double sum = 0.0;
  for (int i = 0; i < a.size(); ++i) {
    double d = a[i] - b[i];
    if (chain_.row(i).type == JointType::revolute) d = wrap_angle(d);
    const auto k = static_cast<std::size_t>(i);
    const double w = k < options_.joint_weights.size() ? options_.joint_weights[k] : 1.0;
    sum += w * d * d;
  }
  return std::sqrt(sum);
}

double SolutionSet::turn_free_gap(const JointVector& a, const JointVector& b) const {
  double worst = 0.0;
  for (int i = 0; i < a.size(); ++i) {
    double d = a[i] - b[i];
    if (chain_.row(i).type == JointType::revolute) d = wrap_angle(d);
    worst = std::max(worst, std::abs(d));
  }
  return worst;
}

bool SolutionSet::add(const JointVector& q) {
  const Configuration c = labelled_ ? configuration(chain_, q) : Configuration{};
  for (const Entry& e : entries_) {
    const double d = turn_free_distance(q, e.q);
    if (d <= kSamePoint) return false;
    if (d <= options_.distinct_solution_distance && e.configuration.same_branch(c)) return false;
  }
  entries_.push_back({q, c});
  return true;
}

std::vector<SolutionSet::Entry> SolutionSet::sorted(const JointVector& reference) const {
  std::vector<Entry> out = entries_;
  auto rank = [](const Entry& e) {
    const int i = e.configuration.thesis_index();
    return i < 0 ? 8 : i;
  };
  std::stable_sort(out.begin(), out.end(), [&](const Entry& a, const Entry& b) {
    if (rank(a) != rank(b)) return rank(a) < rank(b);
    return joint_distance(a.q, reference, options_.joint_weights) <
           joint_distance(b.q, reference, options_.joint_weights);
  });
  return out;
}

}  // namespace ukms::numeric
