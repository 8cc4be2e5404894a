// One whole optimization of the README's default problem (problems/paper_calm.toml), with its
// evaluation counts. Run: build/bench/optimizer_benchmark  (figures in docs/performance.md).
#include <benchmark/benchmark.h>

#include <string>

#include "boomerang/optimizer.h"
#include "boomerang/problem_file.h"

namespace boomerang {
namespace {

Problem CalmProblem() {
  Problem p;
  std::string error;
  if (!LoadProblemFile(std::string(BOOMERANG_SOURCE_DIR) + "/problems/paper_calm.toml", {}, &p,
                       &error)) {
    throw std::runtime_error(error);
  }
  return p;
}

void BM_OptimizeCalmProblem(benchmark::State& state) {
  const Problem problem = CalmProblem();
  OptimizerOptions options = problem.optimizer;
  options.num_threads = static_cast<int>(state.range(0));
  OptimizationSummary summary;
  for (auto _ : state) {
    summary = Optimize(problem, options);
    benchmark::DoNotOptimize(summary.miss_distance);
  }
  state.counters["global_evaluations"] = static_cast<double>(summary.global_evaluations);
  state.counters["local_evaluations"] = static_cast<double>(summary.local_evaluations);
  state.counters["converged"] = summary.IsSolutionUsable() ? 1.0 : 0.0;
}
BENCHMARK(BM_OptimizeCalmProblem)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace boomerang
