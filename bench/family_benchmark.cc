// Tracing the family of exact returns (TraceReturnFamily, return_family.h): members per second
// for the paper model (problems/paper_wind.toml, three free parameters: one curve) and the
// blade-element sport V (problems/sport_v_wind.toml, its curve through the start),
// the paper's from the optimizer's answer, the sport V's from its [throw], without scatter (the
// members' own flights and sensitivities only), on both cores. A member costs its Newton
// corrections (flights with the Jacobian on ceres::Jet) plus one re-flight and two flights per
// free parameter for its sensitivities (central differences). Run: build/bench/family_benchmark
// (figures in docs/performance.md).
#include <benchmark/benchmark.h>

#include <limits>
#include <string>
#include <vector>

#include "boomerang/family/return_family.h"
#include "boomerang/search/optimizer.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// `max_members` caps the work per iteration (the start included).
// `file.family` has the file's optimize.tolerance (the reader gives it).
void RunFamilyBenchmark(benchmark::State& state, const ProblemFile& file, int max_members) {
  const Problem& problem = file.problem;
  FamilyOptions options = file.family;
  options.max_time_s = std::numeric_limits<double>::infinity();
  options.max_members = max_members;
  options.dispersion_samples = 0;
  options.num_threads = 2;
  long members = 0, flights = 0, jacobian_flights = 0, sensitivity_flights = 0;
  for (auto _ : state) {
    const ReturnFamilySummary family = TraceReturnFamily(problem, options);
    if (!family.HasMembers()) {
      state.SkipWithError(family.message.c_str());
      return;
    }
    members += static_cast<long>(family.members.size());
    flights += family.flights;
    jacobian_flights += family.jacobian_flights;
    sensitivity_flights += family.sensitivity_flights;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["members_per_s"] =
      benchmark::Counter(static_cast<double>(members), benchmark::Counter::kIsRate);
  state.counters["members"] = static_cast<double>(members) / iterations;
  state.counters["flights"] = static_cast<double>(flights) / iterations;
  state.counters["jacobian_flights"] = static_cast<double>(jacobian_flights) / iterations;
  state.counters["sensitivity_flights"] = static_cast<double>(sensitivity_flights) / iterations;
}

// The paper's boomerang in wind: its whole curve (about 30-60 members).
void BM_FamilyPaperWind(benchmark::State& state) {
  ProblemFile file = testing::LoadShippedProblemFile("paper_wind.toml");
  Problem& problem = file.problem;
  // The file's [throw] is the search's start, not a return: start from the optimizer's answer.
  const OptimizationSummary answer =
      Optimize(problem, file.optimizer, file.dispersion, file.family);
  if (!answer.IsConverged()) {
    state.SkipWithError(answer.message.c_str());
    return;
  }
  problem.throw_parameters = answer.best_throw;
  RunFamilyBenchmark(state, file, 200);
}
BENCHMARK(BM_FamilyPaperWind)->Iterations(2)->Unit(benchmark::kSecond)->UseRealTime();

// The blade-element sport V in wind: its [throw] is the optimizer's answer to the digits shown.
// That answer goes out exactly min_range (20 m), which ends its curve within a few members, so
// min_range is relaxed to 15 m; the curve through the start alone (mesh_values 1: speed and spin
// held), its first 12 members.
void BM_FamilySportVWind(benchmark::State& state) {
  ProblemFile file = testing::LoadShippedProblemFile("sport_v_wind.toml");
  Problem& problem = file.problem;
  problem.optimization.min_range = 15.0;
  file.family.mesh_values = 1;
  RunFamilyBenchmark(state, file, 12);
}
BENCHMARK(BM_FamilySportVWind)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace boomerang
