// Forward kinematics of a 6-joint chain (the ABB IRB6400 of the thesis, with a
// tool): ns per call, and a fixed-count run for the instruction count.
//
//   build-*/bin/bench-fk
//   valgrind --tool=callgrind --toggle-collect='ukms::forward_kinematics(*'
//            build-*/bin/bench-fk --benchmark_filter=BM_FkFixedCount
//   (instructions per call = collected Ir / 100000)
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "test_chains.hpp"
#include "ukms/kinematics/configuration.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/kinematics/jacobian.hpp"

namespace {

constexpr std::uint32_t kSeed = 20261212;  // fixed: every run times the same joints
constexpr std::size_t kSamples = 1024;

ukms::Chain tooled_irb6400() {
  ukms::ChainSpec spec = ukms::test::irb6400().spec();
  spec.flange_T_tool = ukms::make_pose(ukms::Vector3(0, 0, 150), ukms::rot_x(0.3));
  return *ukms::Chain::create(spec);
}

std::vector<ukms::JointVector> random_joints(const ukms::Chain& chain) {
  std::mt19937 rng(kSeed);
  std::vector<ukms::JointVector> out;
  for (std::size_t k = 0; k < kSamples; ++k) {
    ukms::JointVector q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(chain.row(i).min, chain.row(i).max)(rng);
    out.push_back(q);
  }
  return out;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const ukms::Chain chain = tooled_irb6400();
  const auto qs = random_joints(chain);
  std::size_t k = 0;
  for (auto _ : state) {
    ukms::Pose T = ukms::forward_kinematics(chain, qs[k++ & (kSamples - 1)]);
    benchmark::DoNotOptimize(T);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardKinematics);

void BM_FkFixedCount(benchmark::State& state) {
  const ukms::Chain chain = tooled_irb6400();
  const auto qs = random_joints(chain);
  std::size_t k = 0;
  for (auto _ : state) {
    ukms::Pose T = ukms::forward_kinematics(chain, qs[k++ & (kSamples - 1)]);
    benchmark::DoNotOptimize(T);
  }
}
BENCHMARK(BM_FkFixedCount)->Iterations(100000);

void BM_LinkFrames(benchmark::State& state) {
  const ukms::Chain chain = tooled_irb6400();
  const auto qs = random_joints(chain);
  std::vector<ukms::Pose> frames;
  std::size_t k = 0;
  for (auto _ : state) {
    ukms::link_frames(chain, qs[k++ & (kSamples - 1)], frames);
    benchmark::DoNotOptimize(frames.data());
  }
}
BENCHMARK(BM_LinkFrames);

void BM_Jacobian(benchmark::State& state) {
  const ukms::Chain chain = tooled_irb6400();
  const auto qs = random_joints(chain);
  std::size_t k = 0;
  for (auto _ : state) {
    ukms::Jacobian J = ukms::jacobian(chain, qs[k++ & (kSamples - 1)]);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_Jacobian);

void BM_Configuration(benchmark::State& state) {
  const ukms::Chain chain = tooled_irb6400();
  const auto qs = random_joints(chain);
  std::size_t k = 0;
  for (auto _ : state) {
    ukms::Configuration c = ukms::configuration(chain, qs[k++ & (kSamples - 1)]);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_Configuration);

}  // namespace
