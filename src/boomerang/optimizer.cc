#include "boomerang/optimizer.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "boomerang/dispersion.h"
#include "boomerang/global_search.h"
#include "boomerang/local_polish.h"
#include "boomerang/parallel_for.h"
#include "boomerang/simulation.h"
#include "boomerang/throw_objective.h"

namespace boomerang {
namespace {

using Clock = std::chrono::steady_clock;

// A constraint is met when its residual is within this fraction of the miss tolerance (10 um by
// default): Levenberg-Marquardt puts binding constraints exactly on their limit, where rounding
// alone would otherwise decide.
constexpr double kConstraintSlack = 1e-3;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Serialises progress reports from the worker threads and remembers a stop request.
class ProgressReporter {
 public:
  ProgressReporter(const OptimizerOptions& options, Clock::time_point start)
      : callback_(options.progress), start_(start) {}

  // Returns false once a stop was requested (by the callback, now or before).
  bool Report(std::string_view stage, long evaluations, double best_miss) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return false;
    if (callback_) {
      // The local stage polishes several candidates at once and each reports its own miss: the
      // observer is promised the best so far over all of them.
      auto it = best_by_stage_.find(stage);
      if (it == best_by_stage_.end()) it = best_by_stage_.emplace(stage, best_miss).first;
      it->second = std::min(it->second, best_miss);
      OptimizationProgress p{stage, evaluations, it->second, SecondsSince(start_)};
      if (!callback_(p)) stopped_ = true;
    }
    return !stopped_;
  }
  bool stopped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopped_;
  }

 private:
  std::function<bool(const OptimizationProgress&)> callback_;
  Clock::time_point start_;
  std::mutex mutex_;
  bool stopped_ = false;
  std::map<std::string, double, std::less<>> best_by_stage_;
};

struct Candidate {
  std::vector<double> free_values;
  ObjectiveEvaluation evaluation;  // with the problem's own [simulation] settings
  internal::LocalPolishResult polish;
  bool meets_everything = false;
  bool out_of_time = false;  // max_time_s had passed when its polish ended (or was skipped)
};

bool Better(const Candidate& a, const Candidate& b) {
  if (a.meets_everything != b.meets_everything) return a.meets_everything;
  return a.evaluation.cost < b.evaluation.cost;
}

}  // namespace

std::string_view ToString(TerminationType type) {
  switch (type) {
    case TerminationType::kConverged:
      return "converged";
    case TerminationType::kNoConvergence:
      return "no_convergence";
    case TerminationType::kForcedStop:
      return "forced_stop";
    case TerminationType::kFailure:
      return "failure";
  }
  return "unknown";
}

bool IsValidForOptimization(const Problem& problem, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!IsValid(problem, error)) return false;
  const OptimizationSpec& spec = problem.optimization;
  if (spec.FreeParameterCount() == 0) {
    return fail("no throw parameter is free: give at least one range in [optimize.bounds]");
  }
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto& b = spec.bounds[i];
    if (!b) continue;
    const auto key = ThrowParameterKey(static_cast<ThrowParameter>(i));
    if (!std::isfinite(b->lower) || !std::isfinite(b->upper) || !(b->lower < b->upper)) {
      return fail(fmt::format(
          "optimize.bounds.{} must be finite with lower < upper (to fix a parameter, leave it out "
          "of [optimize.bounds])",
          key));
    }
  }
  if (problem.throw_parameters.attitude_zxz) {
    for (ThrowParameter p :
         {ThrowParameter::kLayover, ThrowParameter::kSpinPhase, ThrowParameter::kPitch}) {
      if (spec.bounds[static_cast<int>(p)]) {
        return fail(fmt::format(
            "optimize.bounds.{} has no effect when the attitude is given by attitude_zxz",
            ThrowParameterKey(p)));
      }
    }
  }
  const auto finite_or_unset = [](const std::optional<double>& v) {
    return !v || std::isfinite(*v);
  };
  if (!std::isfinite(spec.min_range) || !finite_or_unset(spec.max_height) ||
      !finite_or_unset(spec.min_flight_time) || !finite_or_unset(spec.max_catch_speed)) {
    return fail("optimize constraints must be finite");
  }
  if (!std::isfinite(problem.objective.catch_speed_weight) ||
      problem.objective.catch_speed_weight < 0.0) {
    return fail("objective.catch_speed_weight must be finite and >= 0");
  }
  if (problem.objective.robust) {
    std::string why;
    if (!IsValidForDispersion(problem, problem.dispersion, &why)) return fail(why);
    if (!problem.dispersion.HasScatter()) {
      return fail(
          "objective.robust needs scatter: give at least one standard deviation > 0 in "
          "[dispersion]");
    }
    if (problem.objective.robust_samples < 1 || problem.objective.robust_samples > 256) {
      return fail("objective.robust_samples must be in [1, 256]");
    }
  }
  return true;
}

namespace {

// The wall-clock time at which max_time_s runs out (capped so that a huge limit cannot overflow
// the clock).
Clock::time_point DeadlineOf(const OptimizerOptions& options, Clock::time_point start_time) {
  return start_time + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(std::min(options.max_time_s, 1e7)));
}

// The search's copy of a judge: the same objective, whose flights stop at the deadline. The judge
// itself has none, so that a throw found just before max_time_s is not refused because its check
// flight started just after it.
ThrowObjective WithDeadline(ThrowObjective judge, Clock::time_point deadline) {
  judge.set_deadline(deadline);
  return judge;
}

// One robust polish: Levenberg-Marquardt on `judge`'s robust objective from `start`, reported
// as `stage`.
struct RobustPolish {
  std::vector<double> best;
  ObjectiveEvaluation at_best;
  long evaluations = 0;  // of the objective, each K flights
  std::string termination;
  bool out_of_time = false;
};

// `at_start` is judge.Evaluate(start). Both ends are judged without the deadline, like the
// nominal candidates.
RobustPolish PolishRobustly(const ThrowObjective& judge, const std::vector<double>& start,
                            const ObjectiveEvaluation& at_start, const OptimizerOptions& options,
                            Clock::time_point start_time, ProgressReporter& reporter,
                            std::string_view stage) {
  const ThrowObjective objective = WithDeadline(judge, DeadlineOf(options, start_time));
  long iterations = 0;
  const auto on_iteration = [&](double rms) { return reporter.Report(stage, ++iterations, rms); };
  const double time_left = std::max(0.0, options.max_time_s - SecondsSince(start_time));
  const internal::LocalPolishResult polish = internal::RunLocalPolish(
      objective, start, options.max_local_iterations, time_left, on_iteration, options.num_threads);
  RobustPolish result;
  result.out_of_time = SecondsSince(start_time) >= options.max_time_s;
  result.best = polish.best;
  result.at_best = judge.Evaluate(result.best.data());
  result.evaluations = polish.evaluations + 1;
  result.termination = polish.termination;
  // Levenberg-Marquardt accepts only descending steps; keep the start should rounding disagree.
  if (!(result.at_best.cost <= at_start.cost)) {
    result.best = start;
    result.at_best = at_start;
  }
  return result;
}

// The robust stage, from the nominal answer: Levenberg-Marquardt on the expected squared miss
// over the common random samples, then, with robust_measure = catch_probability, on the smoothed
// fraction caught from there (its gradient vanishes for samples far outside the catch circle, so
// it needs a start that already brings most of them near: the squared-miss answer). It starts in
// the nominal return's basin on purpose: the forgiving throw of interest is the one near a throw
// that comes back, and a global search on the K-times dearer objective would cost K times the
// nominal search. The misses, hence the mean squared miss and the smoothed fraction caught, do
// not depend on the measure: any judge's evaluation of a throw gives both.
RobustOptimum RunRobustStage(const Problem& problem, const OptimizerOptions& options,
                             const OptimizationSummary& nominal, Clock::time_point start_time,
                             ProgressReporter& reporter) {
  Problem squared_miss_problem = problem;
  squared_miss_problem.objective.robust_measure = RobustMeasure::kMeanSquaredMiss;
  const ThrowObjective squared_miss_judge(squared_miss_problem, problem.simulation);
  const std::vector<double> start =
      squared_miss_judge.FreeValues(ToThrowVector(nominal.best_throw));
  const ObjectiveEvaluation nominal_squared_miss = squared_miss_judge.Evaluate(start.data());
  RobustPolish polish = PolishRobustly(squared_miss_judge, start, nominal_squared_miss, options,
                                       start_time, reporter, "robust");
  polish.evaluations += 1;
  RobustOptimum r;
  r.measure = problem.objective.robust_measure;
  if (r.measure == RobustMeasure::kCatchProbability && !reporter.stopped() && !polish.out_of_time) {
    const ThrowObjective catch_judge(problem, problem.simulation);
    const ObjectiveEvaluation nominal_catch = catch_judge.Evaluate(start.data());
    const RobustPolish catch_polish =
        PolishRobustly(catch_judge, polish.best, catch_judge.Evaluate(polish.best.data()), options,
                       start_time, reporter, "catch");
    polish.evaluations += catch_polish.evaluations + 2;
    polish.termination =
        "squared miss: " + polish.termination + "; catch probability: " + catch_polish.termination;
    polish.out_of_time = catch_polish.out_of_time;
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
  FlightRunOptions run;
  run.record_samples = options.record_trajectory;
  r.flight = Simulate(robust_problem, run);
  r.miss_distance = r.flight.return_point.miss_distance;
  r.common_samples = squared_miss_judge.num_robust_samples();
  r.nominal_mean_squared_miss = nominal_squared_miss.mean_squared_miss;
  r.robust_mean_squared_miss = polish.at_best.mean_squared_miss;
  r.nominal_smoothed_catch_probability = nominal_squared_miss.smoothed_catch_probability;
  r.robust_smoothed_catch_probability = polish.at_best.smoothed_catch_probability;
  r.evaluations = polish.evaluations;
  r.termination = polish.termination;
  r.time_limit_reached = polish.out_of_time;

  DispersionOptions dispersion_options;
  dispersion_options.num_threads = options.num_threads;
  dispersion_options.compute_sensitivity = false;
  const DispersionResult nominal_scatter =
      RunDispersion(nominal.problem, problem.dispersion, dispersion_options);
  const DispersionResult robust_scatter =
      RunDispersion(robust_problem, problem.dispersion, dispersion_options);
  r.nominal_catch_probability = nominal_scatter.catch_probability;
  r.robust_catch_probability = robust_scatter.catch_probability;
  r.nominal_rms_miss = nominal_scatter.rms_miss;
  r.robust_rms_miss = robust_scatter.rms_miss;
  return r;
}

}  // namespace

OptimizationSummary Optimize(const Problem& problem, const OptimizerOptions& options) {
  const Clock::time_point start_time = Clock::now();
  std::string error;
  if (!IsValidForOptimization(problem, &error)) throw std::invalid_argument("Optimize: " + error);
  if (!options.IsValid(&error)) throw std::invalid_argument("Optimize: " + error);
  if (problem.objective.robust) {
    // First the throw that returns when thrown exactly, then the robust one beside it.
    Problem nominal_problem = problem;
    nominal_problem.objective.robust = false;
    OptimizationSummary summary = Optimize(nominal_problem, options);
    ProgressReporter reporter(options, start_time);
    if (summary.termination_type != TerminationType::kForcedStop) {
      summary.robust = RunRobustStage(problem, options, summary, start_time, reporter);
      summary.time_limit_reached = summary.time_limit_reached || summary.robust->time_limit_reached;
    }
    summary.problem.objective.robust = true;
    summary.wall_time_s = SecondsSince(start_time);
    return summary;
  }

  SimulationOptions global_simulation = problem.simulation;
  global_simulation.tolerance =
      std::max(problem.simulation.tolerance, options.global_stage_tolerance);
  Problem global_problem = problem;
  if (options.averaged_global_stage &&
      problem.aerodynamics.model == AerodynamicModel::kBladeElement) {
    global_problem.aerodynamics.model = AerodynamicModel::kAveraged;
  }
  // max_time_s reaches into every flight of the search, so that one long flight cannot overrun
  // it; each start's candidate is judged without it (WithDeadline).
  const Clock::time_point deadline = DeadlineOf(options, start_time);
  const ThrowObjective global_objective =
      WithDeadline(ThrowObjective(global_problem, global_simulation), deadline);
  const ThrowObjective judge_objective(problem, problem.simulation);
  const ThrowObjective final_objective = WithDeadline(judge_objective, deadline);
  std::vector<double> start = global_objective.FreeValues(ToThrowVector(problem.throw_parameters));
  for (size_t i = 0; i < start.size(); ++i) {
    start[i] = std::clamp(start[i], global_objective.lower_bounds()[i],
                          global_objective.upper_bounds()[i]);
  }
  ProgressReporter reporter(options, start_time);
  const auto time_left = [&]() {
    return std::max(0.0, options.max_time_s - SecondsSince(start_time));
  };

  OptimizationSummary summary;
  const int starts = options.num_starts;

  // Stage 1: independent global searches. DIRECT is deterministic, so its starts search slabs
  // of the box along the first free parameter; the stochastic algorithms search the whole box
  // with seeds seed, seed + 1, ...
  std::vector<internal::GlobalSearchResult> global(starts);
  std::atomic<long> global_evaluations{0};
  if (options.global_algorithm != GlobalAlgorithm::kNone) {
    internal::RunParallel(starts, options.num_threads, [&](int k) {
      // The budget shared out exactly: the first max_evaluations % starts starts get one more.
      const long budget =
          options.max_evaluations / starts + (k < options.max_evaluations % starts ? 1 : 0);
      // ThrowObjective keeps no state between calls: the threads share it.
      std::vector<double> lower = global_objective.lower_bounds();
      std::vector<double> upper = global_objective.upper_bounds();
      if (options.global_algorithm == GlobalAlgorithm::kDirectL && starts > 1) {
        const double width = (upper[0] - lower[0]) / starts;
        const double lo = lower[0];
        lower[0] = lo + width * k;
        upper[0] = k + 1 == starts ? upper[0] : lo + width * (k + 1);
      }
      const auto on_evaluation = [&](double best_miss) {
        const long total = ++global_evaluations;
        return reporter.Report("global", total, best_miss);
      };
      global[k] = internal::RunGlobalSearch(global_objective, options, lower, upper, start, budget,
                                            time_left(), options.seed + static_cast<unsigned>(k),
                                            on_evaluation);
    });
  } else {
    global.assign(1, internal::GlobalSearchResult{});
    global[0].best = start;
    global[0].termination = "skipped";
  }
  for (const auto& g : global) summary.global_evaluations += g.evaluations;

  // The global history, merged as if the starts had run in lock step, so it is deterministic.
  {
    double best = std::numeric_limits<double>::infinity();
    long longest = 0;
    for (const auto& g : global) {
      if (!g.history.empty()) longest = std::max(longest, g.history.back().first);
    }
    std::vector<size_t> next(global.size(), 0);
    for (long e = 1; e <= longest; ++e) {
      for (size_t k = 0; k < global.size(); ++k) {
        const auto& h = global[k].history;
        while (next[k] < h.size() && h[next[k]].first == e) {
          if (h[next[k]].second < best) {
            best = h[next[k]].second;
            summary.history.push_back({"global", e * static_cast<long>(global.size()), best});
          }
          ++next[k];
        }
      }
    }
  }

  // Stage 2: polish every start's best with Ceres (in parallel), then judge each candidate by
  // the problem's own integrator settings.
  std::vector<Candidate> candidates(global.size());
  std::atomic<long> local_iterations{0};
  internal::RunParallel(static_cast<int>(global.size()), options.num_threads, [&](int k) {
    Candidate& c = candidates[k];
    c.free_values = global[k].best;
    if (options.local == LocalStage::kCeres && !reporter.stopped() && time_left() > 0.0) {
      const auto on_iteration = [&](double miss) {
        return reporter.Report("local", ++local_iterations, miss);
      };
      c.polish = internal::RunLocalPolish(final_objective, c.free_values,
                                          options.max_local_iterations, time_left(), on_iteration);
      c.free_values = c.polish.best;
    }
    c.out_of_time = time_left() <= 0.0;
    c.evaluation = judge_objective.Evaluate(c.free_values.data());
    c.meets_everything = !c.evaluation.failed && c.evaluation.miss_distance <= options.tolerance &&
                         DescribeConstraintViolations(problem.optimization, c.evaluation,
                                                      kConstraintSlack * options.tolerance)
                             .empty();
  });
  size_t best_index = 0;
  for (size_t k = 1; k < candidates.size(); ++k) {
    if (Better(candidates[k], candidates[best_index])) best_index = k;
  }
  const Candidate& best = candidates[best_index];
  for (const Candidate& c : candidates) summary.local_evaluations += c.polish.evaluations;
  summary.global_termination = global[std::min(best_index, global.size() - 1)].termination;
  summary.local_termination =
      options.local == LocalStage::kCeres ? best.polish.termination : "skipped";
  summary.history.push_back({"local", summary.local_evaluations, best.evaluation.miss_distance});

  // The answer: the best throw flown with the problem's own settings, the whole flight.
  summary.problem = problem;
  SetFromThrowVector(final_objective.FullThrow(best.free_values.data()),
                     &summary.problem.throw_parameters);
  summary.best_throw = summary.problem.throw_parameters;
  FlightRunOptions final_run;
  final_run.record_samples = options.record_trajectory;
  summary.flight = Simulate(summary.problem, final_run);
  summary.miss_distance = summary.flight.return_point.miss_distance;
  summary.constraint_violations = DescribeConstraintViolations(
      problem.optimization, best.evaluation, kConstraintSlack * options.tolerance);

  // The time limit cut a stage short if a global start ran out of time, or if no time was
  // left when a polish ended (Ceres stopped on max_solver_time or was skipped).
  for (const Candidate& c : candidates) {
    summary.time_limit_reached = summary.time_limit_reached || c.out_of_time;
  }
  for (const auto& g : global)
    summary.time_limit_reached = summary.time_limit_reached || g.out_of_time;

  bool forced = reporter.stopped();
  for (const auto& g : global) forced = forced || g.forced_stop;
  if (best.meets_everything) {
    summary.termination_type = TerminationType::kConverged;
    summary.message = fmt::format(
        "found a throw that returns within {:.3g} m of the catch point "
        "(miss {:.3g} m)",
        options.tolerance, summary.miss_distance);
  } else if (forced) {
    summary.termination_type = TerminationType::kForcedStop;
    summary.message =
        fmt::format("stopped on request; best miss so far {:.3g} m", summary.miss_distance);
  } else if (SecondsSince(start_time) >= options.max_time_s) {
    summary.termination_type = TerminationType::kNoConvergence;
    summary.message = fmt::format(
        "the time limit of {:.3g} s (max_time_s) passed before a returning throw was found; best "
        "miss {:.3g} m",
        options.max_time_s, summary.miss_distance);
  } else if (best.evaluation.failed) {
    summary.termination_type = TerminationType::kFailure;
    summary.message = "no throw in the bounds could be simulated: " + summary.flight.message;
  } else {
    summary.termination_type = TerminationType::kNoConvergence;
    std::string why;
    if (summary.miss_distance > options.tolerance) {
      why = fmt::format("the best throw misses by {:.3g} m (tolerance {:.3g} m)",
                        summary.miss_distance, options.tolerance);
      if (summary.flight.return_point.kind == ReturnKind::kLandedFirst) {
        why += ": it lands before it comes back";
      } else if (summary.flight.return_point.kind == ReturnKind::kEndedFirst) {
        why += ": it has not come back when the simulation ends";
      }
    }
    if (!summary.constraint_violations.empty()) {
      why += (why.empty() ? "" : "; and ") + summary.constraint_violations;
    }
    summary.message = "no returning throw found: " + why;
  }
  summary.wall_time_s = SecondsSince(start_time);
  return summary;
}

}  // namespace boomerang
