// One whole optimization of the README's default problem (problems/paper_calm.toml) and of the
// blade-element sport boomerang (problems/sport_v.toml), with their evaluation counts, and
// the local stage's unit of work: one residual-and-Jacobian evaluation (a flight on ceres::Jet).
// Run: build/bench/optimizer_benchmark  (figures in docs/performance.md).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "boomerang/io/problem_file.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/throw_objective.h"
#include "boomerang/search/optimizer.h"
#include "source_paths.h"

namespace boomerang {
namespace {

ProblemFile ShippedProblem(const std::string& file) {
  ProblemFile f;
  std::string error;
  if (!LoadProblemFile(testing::SourceDir() + "/problems/" + file, {}, &f, &error)) {
    throw std::runtime_error(error);
  }
  return f;
}

void BM_OptimizeCalmProblem(benchmark::State& state) {
  const ProblemFile file = ShippedProblem("paper_calm.toml");
  OptimizerOptions options = file.optimizer;
  options.num_threads = static_cast<int>(state.range(0));
  OptimizationSummary summary;
  for (auto _ : state) {
    summary = Optimize(file.problem, options, file.dispersion, file.family);
    benchmark::DoNotOptimize(summary.miss_distance);
  }
  state.counters["global_evaluations"] = static_cast<double>(summary.global_evaluations);
  state.counters["local_evaluations"] = static_cast<double>(summary.local_evaluations);
  state.counters["converged"] = summary.IsConverged() ? 1.0 : 0.0;
}
BENCHMARK(BM_OptimizeCalmProblem)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The blade-element sport boomerang held to the throwers' rules: a whole optimization on both
// cores.
void BM_OptimizeSportV(benchmark::State& state) {
  const ProblemFile file = ShippedProblem("sport_v.toml");
  OptimizationSummary summary;
  for (auto _ : state) {
    summary = Optimize(file.problem, file.optimizer, file.dispersion, file.family);
    benchmark::DoNotOptimize(summary.miss_distance);
  }
  state.counters["global_evaluations"] = static_cast<double>(summary.global_evaluations);
  state.counters["local_evaluations"] = static_cast<double>(summary.local_evaluations);
  state.counters["converged"] = summary.IsConverged() ? 1.0 : 0.0;
}
BENCHMARK(BM_OptimizeSportV)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// One residual-and-Jacobian evaluation at the file's [throw], as the local stage does it:
// paper_calm.toml (the paper model, five free parameters) and sport_v.toml (blade elements,
// four free parameters).
void BM_ResidualJacobian(benchmark::State& state, const std::string& file) {
  const Problem problem = ShippedProblem(file).problem;
  const ThrowObjective objective(problem, problem.simulation);
  const std::vector<double> free_values =
      objective.FreeValues(ToThrowVector(problem.throw_parameters));
  std::vector<double> residuals, jacobian;
  for (auto _ : state) {
    internal::EvaluateResidualJacobian(objective, free_values, &residuals, &jacobian);
    benchmark::DoNotOptimize(jacobian.data());
  }
  state.counters["free_parameters"] = objective.num_free();
}
// The same flight in double alone (the Jacobian's flight takes the same steps): the ratio of the
// two is what the derivatives cost.
void BM_Residuals(benchmark::State& state, const std::string& file) {
  const Problem problem = ShippedProblem(file).problem;
  const ThrowObjective objective(problem, problem.simulation);
  const std::vector<double> free_values =
      objective.FreeValues(ToThrowVector(problem.throw_parameters));
  for (auto _ : state) {
    const ObjectiveEvaluation e = objective.Evaluate(free_values.data());
    benchmark::DoNotOptimize(e.cost);
  }
}
BENCHMARK_CAPTURE(BM_Residuals, paper_calm, std::string("paper_calm.toml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Residuals, sport_v, std::string("sport_v.toml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ResidualJacobian, paper_calm, std::string("paper_calm.toml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ResidualJacobian, sport_v, std::string("sport_v.toml"))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace boomerang
