// The GPF solver's speed: ns per eight-solution solve on random reachable poses,
// for the raw solver call (model built once) and through IkSolver::solve (the plugin,
// with and without verification). Instructions per solve: run under callgrind, e.g.
//   valgrind --tool=callgrind --toggle-collect='ukms::gpf::solve*'
//            bench-gpf --benchmark_filter=raw/irb6400 --benchmark_min_time=0.01
// (one command line)
// and divide Ir by the calls of ukms::gpf::solve (callgrind_annotate --inclusive=yes).
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "gpf_ik.hpp"
#include "test_chains.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/plugin/registry.hpp"

using namespace ukms;

namespace {

constexpr std::uint64_t kSeed = 42;

// Poses reached by random joint vectors: every one has 4 or 8 solutions.
std::vector<Pose> reachable_poses(const Chain& chain, int count) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> turn(-kPi, kPi);
  std::vector<Pose> out;
  for (int i = 0; i < count; ++i) {
    JointVector q(6);
    for (int j = 0; j < 6; ++j) q[j] = turn(rng);
    out.push_back(forward_kinematics(chain, q));
  }
  return out;
}

Chain robot(int which) { return which == 0 ? test::irb6400() : test::arcmate120il(); }

void raw(benchmark::State& state, int which) {
  const Chain chain = robot(which);
  const gpf::GpfModel model = *gpf::make_gpf_model(chain);
  const std::vector<Pose> poses = reachable_poses(chain, 1024);
  gpf::GpfSolutions out;
  std::size_t i = 0, solutions = 0;
  for (auto _ : state) {
    gpf::solve(model, poses[i++ & 1023], {}, 1e-3, out);
    solutions += static_cast<std::size_t>(out.count);
    benchmark::DoNotOptimize(out);
  }
  state.counters["solutions_per_solve"] = static_cast<double>(solutions) / static_cast<double>(state.iterations());
}

const IkSolver& plugin() {
  static Registry registry;
  static const IkSolver* solver = [] {
    registry.load(std::string(UKMS_PLUGIN_DIR) + "/ukms-solver-gpf.so");
    return registry.solver("gpf");
  }();
  return *solver;
}

void wrapped(benchmark::State& state, int which, bool verify) {
  const IkSolver* solver = &plugin();
  if (!solver) {
    state.SkipWithError("ukms-solver-gpf.so did not load");
    return;
  }
  const Chain chain = robot(which);
  const std::vector<Pose> poses = reachable_poses(chain, 1024);
  IkOptions options;
  options.verify = verify;
  std::size_t i = 0;
  for (auto _ : state) {
    IkResult r = solver->solve(chain, poses[i++ & 1023], options);
    benchmark::DoNotOptimize(r);
  }
}

}  // namespace

BENCHMARK_CAPTURE(raw, irb6400, 0);
BENCHMARK_CAPTURE(raw, arcmate120il, 1);
BENCHMARK_CAPTURE(wrapped, irb6400_no_verify, 0, false);
BENCHMARK_CAPTURE(wrapped, irb6400_verify, 0, true);
BENCHMARK_CAPTURE(wrapped, arcmate120il_no_verify, 1, false);
