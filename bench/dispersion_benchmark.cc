// Monte Carlo dispersion throughput: 10 000 scattered throws of the paper's standard throw
// (tests/test_problems.h) and of the blade-element sport V (problems/sport_v.toml, a thrower's
// scatter) on 1 and 2 threads. Parallel efficiency = (flights/s on 2 threads) /
// (2 x flights/s on 1 thread). Figures in docs/performance.md.
#include <benchmark/benchmark.h>

#include "boomerang/core/units.h"
#include "boomerang/dispersion/dispersion.h"
#include "test_problems.h"

namespace boomerang {
namespace {

void BM_Dispersion10000PaperThrows(benchmark::State& state) {
  const Problem problem = testing::PaperStandardProblem();
  DispersionSpec spec;
  spec.speed_sd = 0.5;
  spec.elevation_sd = DegreesToRadians(1.0);
  spec.azimuth_sd = DegreesToRadians(1.0);
  spec.spin_rate_sd = RevPerSecondToRadPerSecond(0.3);
  spec.release_height_sd = 0.05;
  spec.gust_horizontal_sd = 0.3;
  spec.gust_vertical_sd = 0.1;
  spec.samples = 10000;
  DispersionOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  options.compute_sensitivity = false;  // the samples only
  for (auto _ : state) {
    const DispersionResult result = RunDispersion(problem, spec, options);
    benchmark::DoNotOptimize(result.mean_return_point);
  }
  state.counters["flights_per_s"] = benchmark::Counter(
      static_cast<double>(spec.samples) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Dispersion10000PaperThrows)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(3);

// The realistic model: the sport V's answer with a practised thrower's scatter, each sample
// flown at the dispersion's default integrator tolerance.
void BM_Dispersion10000SportV(benchmark::State& state) {
  const Problem problem = testing::LoadShippedProblem("sport_v.toml");
  DispersionSpec spec;
  spec.speed_sd = 0.5;
  spec.elevation_sd = DegreesToRadians(1.0);
  spec.layover_sd = DegreesToRadians(2.0);
  spec.spin_rate_sd = RevPerSecondToRadPerSecond(0.3);
  spec.gust_horizontal_sd = 0.3;
  spec.samples = 10000;
  DispersionOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  options.compute_sensitivity = false;
  for (auto _ : state) {
    const DispersionResult result = RunDispersion(problem, spec, options);
    benchmark::DoNotOptimize(result.mean_return_point);
  }
  state.counters["flights_per_s"] = benchmark::Counter(
      static_cast<double>(spec.samples) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Dispersion10000SportV)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace boomerang
