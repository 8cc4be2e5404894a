#include "boomerang/search/robust_stage.h"

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/dispersion/dispersion.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/throw_objective.h"
#include "boomerang/search/exact_answer.h"

namespace boomerang::internal {
namespace {

// One robust polish: Levenberg-Marquardt on `judge`'s robust objective from `start`, reported
// as `stage`.
struct RobustPolish {
  std::vector<double> best;
  ObjectiveEvaluation at_best;
  long evaluations = 0;  // of the objective, each K flights
  std::string termination;
  StopReason stopped_by = StopReason::kNone;
};

// The search's objective for a judge's problem: its flights at the local stage's tolerance (as
// the nominal polish's), stopping with the searches.
ThrowObjective ForSearch(const ThrowObjective& judge, const OptimizerOptions& options,
                         const OptimizationLimits& limits) {
  SimulationOptions simulation = judge.problem().simulation;
  simulation.integrator_tolerance =
      std::max(simulation.integrator_tolerance, options.local_stage_integrator_tolerance);
  ThrowObjective search(judge.problem(), simulation, judge.dispersion());
  search.set_stop_condition(limits.search);
  return search;
}

// `at_start` is judge.Evaluate(start). Both ends are judged by `judge` (limits.answer), like the
// nominal candidates.
RobustPolish PolishRobustly(const ThrowObjective& judge, const std::vector<double>& start,
                            const ObjectiveEvaluation& at_start, const OptimizerOptions& options,
                            const OptimizationLimits& limits, ProgressReporter& reporter,
                            OptimizerStage stage) {
  const ThrowObjective objective = ForSearch(judge, options, limits);
  long iterations = 0;
  const auto on_iteration = [&](double rms) { return reporter.Report(stage, ++iterations, rms); };
  const LocalPolishResult polish = RunLocalPolish(objective, start, options.max_local_iterations,
                                                  limits.search, on_iteration, options.num_threads);
  RobustPolish result;
  result.stopped_by = polish.stopped_by;
  result.best = polish.best;
  result.at_best = judge.Evaluate(result.best.data());
  result.evaluations = polish.evaluations + 1;
  result.termination = polish.termination;
  // Levenberg-Marquardt accepts only descending steps; keep the start should rounding disagree
  // (or should a flight cut by the time limit have spoilt the last point).
  if (!(result.at_best.cost <= at_start.cost)) {
    result.best = start;
    result.at_best = at_start;
  }
  return result;
}

}  // namespace

// It starts in the nominal return's basin on purpose: the forgiving throw of interest is the one
// near a throw that comes back, and a global search on the K-times dearer objective would cost K
// times the nominal search. The catch measure's gradient vanishes for samples far outside the
// catch circle, so it needs a start that already brings most of them near: the squared-miss
// answer. The misses, hence the mean squared miss and the smoothed fraction caught, do not depend
// on the measure: any judge's evaluation of a throw gives both.
RobustOptimum RunRobustStage(const Problem& problem, const OptimizerOptions& options,
                             const DispersionSpec& dispersion, const OptimizationSummary& nominal,
                             const OptimizationLimits& limits, ProgressReporter& reporter) {
  Problem squared_miss_problem = problem;
  squared_miss_problem.objective.robust_measure = RobustMeasure::kMeanSquaredMiss;
  ThrowObjective squared_miss_judge(squared_miss_problem, problem.simulation, dispersion);
  squared_miss_judge.set_stop_condition(limits.answer);
  const std::vector<double> start =
      squared_miss_judge.FreeValues(ToThrowVector(nominal.best_throw));
  const ObjectiveEvaluation nominal_squared_miss = squared_miss_judge.Evaluate(start.data());
  RobustPolish polish = PolishRobustly(squared_miss_judge, start, nominal_squared_miss, options,
                                       limits, reporter, OptimizerStage::kRobust);
  polish.evaluations += 1;
  RobustOptimum r;
  r.measure = problem.objective.robust_measure;
  r.catch_radius = dispersion.catch_radius;
  if (r.measure == RobustMeasure::kCatchProbability && !reporter.stopped() &&
      polish.stopped_by == StopReason::kNone) {
    ThrowObjective catch_judge(problem, problem.simulation, dispersion);
    catch_judge.set_stop_condition(limits.answer);
    const ObjectiveEvaluation nominal_catch = catch_judge.Evaluate(start.data());
    const RobustPolish catch_polish =
        PolishRobustly(catch_judge, polish.best, catch_judge.Evaluate(polish.best.data()), options,
                       limits, reporter, OptimizerStage::kCatch);
    polish.evaluations += catch_polish.evaluations + 2;
    polish.termination =
        "squared miss: " + polish.termination + "; catch probability: " + catch_polish.termination;
    polish.stopped_by = catch_polish.stopped_by;
    polish.best = catch_polish.best;
    polish.at_best = catch_polish.at_best;
    // The nominal throw may cost less on the catch objective than the squared-miss answer the
    // polish started from: the robust throw never costs more than the nominal one.
    if (!(catch_polish.at_best.cost <= nominal_catch.cost)) {
      polish.best = start;
      polish.at_best = nominal_catch;
    }
  }
  const std::vector<double>& best = polish.best;

  Problem robust_problem = nominal.problem;
  SetFromThrowVector(squared_miss_judge.FullThrow(best.data()), &robust_problem.throw_parameters);
  r.robust_throw = robust_problem.throw_parameters;
  ExactAnswer answer = FlyExactAnswer(robust_problem, options, limits);
  r.flight = std::move(answer.flight);
  r.miss_distance = r.flight.return_point.miss_distance;
  r.constraint_violations = std::move(answer.constraint_violations);
  r.common_samples = squared_miss_judge.num_robust_samples();
  r.nominal_mean_squared_miss = nominal_squared_miss.mean_squared_miss;
  r.robust_mean_squared_miss = polish.at_best.mean_squared_miss;
  r.nominal_smoothed_catch_probability = nominal_squared_miss.smoothed_catch_probability;
  r.robust_smoothed_catch_probability = polish.at_best.smoothed_catch_probability;
  r.evaluations = polish.evaluations;
  r.termination = polish.termination;
  r.time_limit_reached = polish.stopped_by == StopReason::kDeadline;
  r.interrupted = polish.stopped_by == StopReason::kInterrupt;

  DispersionOptions dispersion_options;
  dispersion_options.num_threads = options.num_threads;
  dispersion_options.compute_sensitivity = false;
  dispersion_options.stop = limits.answer;
  dispersion_options.clock = limits.clock;
  const DispersionResult nominal_scatter =
      RunDispersion(nominal.problem, dispersion, dispersion_options);
  const DispersionResult robust_scatter =
      RunDispersion(robust_problem, dispersion, dispersion_options);
  r.nominal_catch_probability = nominal_scatter.catch_probability;
  r.robust_catch_probability = robust_scatter.catch_probability;
  if (nominal_scatter.HasReturnStatistics()) r.nominal_rms_miss = nominal_scatter.rms_miss;
  if (robust_scatter.HasReturnStatistics()) r.robust_rms_miss = robust_scatter.rms_miss;
  // What cut the stage short, whichever part it cut: the polish, the comparison's scattered
  // throws or the robust throw's own flight.
  r.time_limit_reached = r.time_limit_reached ||
                         nominal_scatter.stopped_by == StopReason::kDeadline ||
                         robust_scatter.stopped_by == StopReason::kDeadline ||
                         r.flight.end_reason == FlightEndReason::kDeadlinePassed;
  r.interrupted = r.interrupted || nominal_scatter.stopped_by == StopReason::kInterrupt ||
                  robust_scatter.stopped_by == StopReason::kInterrupt ||
                  r.flight.end_reason == FlightEndReason::kInterrupted;
  r.threads_refused = std::max(nominal_scatter.threads_refused, robust_scatter.threads_refused);
  return r;
}

}  // namespace boomerang::internal
