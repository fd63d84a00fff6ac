#pragma once
// The forward-kinematics workload of the benchmarks: the ABB IRB6400 of the thesis
// with a tool, and a fixed set of random joint vectors within its limits, so that
// every run (and every peer in a run) times the same joints.

#include <cstdint>
#include <random>
#include <vector>

#include "test_chains.hpp"

namespace ukms::bench {

constexpr std::uint32_t kFkSeed = 20261212;
constexpr std::size_t kFkSamples = 1024;  // a power of two: the loops index with & (kFkSamples - 1)

inline Chain tooled_irb6400() {
  ChainSpec spec = test::irb6400().spec();
  spec.flange_T_tool = make_pose(Vector3(0, 0, 150), rot_x(0.3));
  return *Chain::create(spec);
}

inline std::vector<JointVector> fk_samples(const Chain& chain) {
  std::mt19937 rng(kFkSeed);
  std::vector<JointVector> out;
  for (std::size_t k = 0; k < kFkSamples; ++k) {
    JointVector q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(chain.row(i).min, chain.row(i).max)(rng);
    out.push_back(q);
  }
  return out;
}

}  // namespace ukms::bench
