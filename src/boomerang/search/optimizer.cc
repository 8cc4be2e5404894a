#include "boomerang/search/optimizer.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "boomerang/core/parallel_for.h"
#include "boomerang/dispersion/dispersion.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/objective/global_search.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/objective_rules.h"
#include "boomerang/objective/optimization_limits.h"
#include "boomerang/objective/progress_reporter.h"
#include "boomerang/objective/throw_objective.h"
#include "boomerang/search/family_stage.h"
#include "boomerang/search/robust_stage.h"

namespace boomerang {
namespace {

struct Candidate {
  std::vector<double> free_values;
  ObjectiveEvaluation evaluation;  // with the problem's own [simulation] settings
  internal::LocalPolishResult polish;
  bool meets_everything = false;
  // What ended its polish early, or kept it from starting (a passed limit, an interrupt).
  StopReason stopped_by = StopReason::kNone;
  // Polished (or, without a local stage, evaluated) and judged; an unpromising start is not when
  // a promising one returns (PolishAndJudge).
  bool judged = false;
};

// A start whose best cost is more than this many times the best start's is polished only if no
// promising one returns.
constexpr double kPromisingCostRatio = 100.0;

bool Better(const Candidate& a, const Candidate& b) {
  if (a.judged != b.judged) return a.judged;
  if (a.meets_everything != b.meets_everything) return a.meets_everything;
  return a.evaluation.cost < b.evaluation.cost;
}

}  // namespace

bool IsValidForOptimization(const Problem& problem, const DispersionSpec& dispersion,
                            const FamilyOptions& family, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!internal::IsValidNominalObjective(problem, error)) return false;
  if (problem.objective.prefer != FamilyPreference::kFirstFound) {
    std::string why;
    if (!family.IsValid(&why)) return fail("objective.prefer: " + why);
    if (!IsValidForDispersion(problem, dispersion, &why)) return fail(why);
  }
  return internal::IsValidRobustObjective(problem, dispersion, error);
}

namespace {

using internal::OptimizationLimits;
using internal::ProgressReporter;

// The three objectives of the nominal search: the global stage's (looser integrator tolerance,
// perhaps the averaged model), the polish's (its own tolerance) and the judge's (the problem's
// own settings); the searches' flights stop with the searches, the judge's only at max_time_s
// itself.
struct NominalObjectives {
  ThrowObjective global;
  ThrowObjective polish;
  ThrowObjective judge;
};

NominalObjectives MakeNominalObjectives(const Problem& problem, const OptimizerOptions& options,
                                        const OptimizationLimits& limits) {
  Problem global_problem = problem;
  if (options.averaged_global_stage &&
      problem.aerodynamics.model == AerodynamicModel::kBladeElement) {
    global_problem.aerodynamics.model = AerodynamicModel::kAveraged;
  }
  SimulationOptions global_simulation = problem.simulation;
  const double global_stage_integrator_tolerance =
      options.global_stage_integrator_tolerance.value_or(
          HasPulsingLoads(global_problem.aerodynamics.model)
              ? OptimizerOptions::kBladeElementGlobalStageIntegratorTolerance
              : OptimizerOptions::kSmoothLoadsGlobalStageIntegratorTolerance);
  global_simulation.integrator_tolerance =
      std::max(problem.simulation.integrator_tolerance, global_stage_integrator_tolerance);
  SimulationOptions local_simulation = problem.simulation;
  local_simulation.integrator_tolerance =
      std::max(problem.simulation.integrator_tolerance, options.local_stage_integrator_tolerance);
  NominalObjectives o{ThrowObjective(global_problem, global_simulation),
                      ThrowObjective(problem, local_simulation),
                      ThrowObjective(problem, problem.simulation)};
  o.global.set_stop_condition(limits.search);
  o.polish.set_stop_condition(limits.search);
  o.judge.set_stop_condition(limits.answer);
  return o;
}

// Stage 1: independent global searches. DIRECT is deterministic, so its starts search slabs of
// the box along the first free parameter; the stochastic algorithms search the whole box with
// seeds seed, seed + 1, ... Once one start reaches the stop value the others stop too, as if
// they ran in lock step: each is cut back to as many evaluations as the first success took
// (global_search.h), so the result does not depend on the threads' timing.
std::vector<internal::GlobalSearchResult> RunGlobalStage(const ThrowObjective& objective,
                                                         const std::vector<double>& start,
                                                         const OptimizerOptions& options,
                                                         const OptimizationLimits& limits,
                                                         ProgressReporter& reporter,
                                                         int* threads_refused) {
  const int starts = options.num_starts;
  *threads_refused = 0;
  if (options.global_algorithm == GlobalAlgorithm::kNone) {
    std::vector<internal::GlobalSearchResult> skipped(1);
    skipped[0].best = start;
    skipped[0].termination = "skipped";
    return skipped;
  }
  std::vector<internal::GlobalSearchResult> global(starts);
  std::atomic<long> evaluations{0};
  internal::SharedStopEvaluation first_success;
  *threads_refused = internal::RunParallel(starts, options.num_threads, [&](int k) {
    // The budget shared out exactly: the first max_evaluations % starts starts get one more
    // (OptimizerOptions::IsValid ensures at least one each).
    const long budget =
        options.max_evaluations / starts + (k < options.max_evaluations % starts ? 1 : 0);
    // ThrowObjective keeps no state between calls: the threads share it.
    std::vector<double> lower = objective.lower_bounds();
    std::vector<double> upper = objective.upper_bounds();
    if (options.global_algorithm == GlobalAlgorithm::kDirectL && starts > 1) {
      const double width = (upper[0] - lower[0]) / starts;
      const double lo = lower[0];
      lower[0] = lo + width * k;
      upper[0] = k + 1 == starts ? upper[0] : lo + width * (k + 1);
    }
    const auto on_evaluation = [&](double best_miss) {
      return reporter.Report(OptimizerStage::kGlobal, ++evaluations, best_miss);
    };
    global[k] = internal::RunGlobalSearch(objective, options, lower, upper, start, budget,
                                          limits.search, options.seed + static_cast<unsigned>(k),
                                          on_evaluation, &first_success);
  });
  for (internal::GlobalSearchResult& g : global) {
    internal::TruncateGlobalSearch(first_success.evaluations.load(), &g);
  }
  return global;
}

// The global history, merged as if the starts had run in lock step, so it is deterministic.
void MergeGlobalHistory(const std::vector<internal::GlobalSearchResult>& global,
                        std::vector<MissHistoryEntry>* history) {
  double best = std::numeric_limits<double>::infinity();
  long longest = 0;
  for (const auto& g : global) {
    if (!g.improvements.empty()) longest = std::max(longest, g.improvements.back().evaluation);
  }
  std::vector<size_t> next(global.size(), 0);
  for (long e = 1; e <= longest; ++e) {
    for (size_t k = 0; k < global.size(); ++k) {
      const auto& h = global[k].improvements;
      while (next[k] < h.size() && h[next[k]].evaluation == e) {
        if (h[next[k]].miss < best) {
          best = h[next[k]].miss;
          history->push_back({OptimizerStage::kGlobal, e * static_cast<long>(global.size()), best});
        }
        ++next[k];
      }
    }
  }
}

// Stage 2: polish every start's best with Ceres (in parallel), then judge each candidate by the
// problem's own integrator settings.
std::vector<Candidate> PolishAndJudge(const Problem& problem, const NominalObjectives& objectives,
                                      const std::vector<internal::GlobalSearchResult>& global,
                                      const OptimizerOptions& options,
                                      const OptimizationLimits& limits, ProgressReporter& reporter,
                                      int* threads_refused) {
  std::vector<Candidate> candidates(global.size());
  std::atomic<long> iterations{0};
  const auto polish_and_judge = [&](int k) {
    Candidate& c = candidates[k];
    c.judged = true;
    c.free_values = global[k].best;
    c.stopped_by = limits.search.Check();
    if (options.local == LocalStage::kCeres && !reporter.stopped() &&
        c.stopped_by == StopReason::kNone) {
      const auto on_iteration = [&](double miss) {
        return reporter.Report(OptimizerStage::kLocal, ++iterations, miss);
      };
      c.polish =
          internal::RunLocalPolish(objectives.polish, c.free_values, options.max_local_iterations,
                                   limits.search, on_iteration, 1, options.StopCost());
      c.free_values = c.polish.best;
      c.stopped_by = c.polish.stopped_by;
    }
    c.evaluation = objectives.judge.Evaluate(c.free_values.data());
    c.meets_everything = ReturnsAndMeetsConstraints(
        problem.optimization, c.evaluation, options.return_tolerance_m, options.return_tolerance_m);
  };
  // The promising starts first: those that reached the stop value if any did, else those whose
  // best cost is within kPromisingCostRatio of the best start's (a miss within a factor of 10),
  // or within the tolerance. The others are polished only if none of these returns: a start whose
  // search ended a hundred times further from a return than another's rarely polishes into one,
  // and its polish, which then runs until it stalls, would cost more than the one that succeeds
  // (docs/performance.md).
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& g : global) best_cost = std::min(best_cost, g.best_cost);
  const bool some_start_returned = best_cost <= options.StopCost();
  std::vector<int> first, later;
  for (int k = 0; k < static_cast<int>(global.size()); ++k) {
    const bool promising =
        options.local != LocalStage::kCeres ||
        (some_start_returned ? global[k].best_cost <= options.StopCost()
                             : global[k].best_cost <= kPromisingCostRatio * best_cost ||
                                   global[k].best_miss <= options.return_tolerance_m);
    (promising ? first : later).push_back(k);
  }
  *threads_refused = std::max(
      *threads_refused, internal::RunParallel(static_cast<int>(first.size()), options.num_threads,
                                              [&](int i) { polish_and_judge(first[i]); }));
  bool answered = false, stopped = reporter.stopped();
  for (int k : first) {
    answered = answered || candidates[k].meets_everything;
    stopped = stopped || candidates[k].stopped_by != StopReason::kNone;
  }
  if (!answered && !stopped) {
    *threads_refused = std::max(
        *threads_refused, internal::RunParallel(static_cast<int>(later.size()), options.num_threads,
                                                [&](int i) { polish_and_judge(later[i]); }));
  } else {
    for (int k : later) candidates[k].free_values = global[k].best;
  }
  return candidates;
}

// Why the search ended, in the summary's terms, once the answer is known.
void SetTermination(const OptimizerOptions& options, const Candidate& best, bool forced,
                    bool interrupted, OptimizationSummary* summary) {
  const FlightResult& flight = summary->flight;
  if (interrupted) {
    summary->termination_type = TerminationType::kInterrupted;
    summary->message =
        fmt::format("interrupted; the best throw so far {} (miss {:.3g} m)",
                    best.meets_everything ? "returns within the tolerance" : "does not return",
                    summary->miss_distance);
  } else if (best.meets_everything) {
    summary->termination_type = TerminationType::kConverged;
    summary->message =
        fmt::format("found a throw that returns within {:.3g} m of the catch point (miss {:.3g} m)",
                    options.return_tolerance_m, summary->miss_distance);
  } else if (forced) {
    summary->termination_type = TerminationType::kForcedStop;
    summary->message =
        fmt::format("stopped on request; best miss so far {:.3g} m", summary->miss_distance);
  } else if (best.evaluation.end_reason == FlightEndReason::kDeadlinePassed ||
             flight.end_reason == FlightEndReason::kDeadlinePassed) {
    summary->termination_type = TerminationType::kNoConvergence;
    summary->message = fmt::format(
        "the time limit of {:.3g} s (max_time_s) passed before the best throw's flight could be "
        "finished",
        options.max_time_s);
  } else if (summary->time_limit_reached) {
    summary->termination_type = TerminationType::kNoConvergence;
    summary->message = fmt::format(
        "the time limit of {:.3g} s (max_time_s) passed before a returning throw was found; best "
        "miss {:.3g} m",
        options.max_time_s, summary->miss_distance);
  } else if (best.evaluation.failed) {
    summary->termination_type = TerminationType::kFailure;
    summary->message = "no throw in the bounds could be simulated: " + flight.Message();
  } else {
    summary->termination_type = TerminationType::kNoConvergence;
    std::string why;
    if (summary->miss_distance > options.return_tolerance_m) {
      why = fmt::format("the best throw misses by {:.3g} m (tolerance {:.3g} m)",
                        summary->miss_distance, options.return_tolerance_m);
      if (flight.return_point.kind == ReturnKind::kLandedFirst) {
        why += ": it lands before it comes back";
      } else if (flight.return_point.kind == ReturnKind::kEndedFirst) {
        why += ": it has not come back when the simulation ends";
      }
    }
    if (!summary->constraint_violations.empty()) {
      why += (why.empty() ? "" : "; and ") + summary->constraint_violations;
    }
    summary->message = "no returning throw found: " + why;
  }
}

// The nominal optimization: the throw that returns when thrown exactly.
OptimizationSummary OptimizeNominal(const Problem& problem, const OptimizerOptions& options,
                                    const OptimizationLimits& limits, ProgressReporter& reporter) {
  const NominalObjectives objectives = MakeNominalObjectives(problem, options, limits);
  const std::vector<double> start =
      objectives.global.FreeValuesInBox(ToThrowVector(problem.throw_parameters));

  OptimizationSummary summary;
  summary.threads_asked = options.num_threads;
  const std::vector<internal::GlobalSearchResult> global =
      RunGlobalStage(objectives.global, start, options, limits, reporter, &summary.threads_refused);
  for (const auto& g : global) summary.global_evaluations += g.evaluations;
  MergeGlobalHistory(global, &summary.history);

  const std::vector<Candidate> candidates = PolishAndJudge(
      problem, objectives, global, options, limits, reporter, &summary.threads_refused);
  size_t best_index = 0;
  for (size_t k = 1; k < candidates.size(); ++k) {
    if (Better(candidates[k], candidates[best_index])) best_index = k;
  }
  const Candidate& best = candidates[best_index];
  for (const Candidate& c : candidates) summary.local_evaluations += c.polish.evaluations;
  summary.global_termination = global[std::min(best_index, global.size() - 1)].termination;
  summary.local_termination =
      options.local == LocalStage::kCeres ? best.polish.termination : "skipped";
  summary.history.push_back(
      {OptimizerStage::kLocal, summary.local_evaluations, best.evaluation.miss_distance});

  // The answer: the best throw flown with the problem's own settings, the whole flight.
  summary.problem = problem;
  SetFromThrowVector(objectives.judge.FullThrow(best.free_values.data()),
                     &summary.problem.throw_parameters);
  summary.best_throw = summary.problem.throw_parameters;
  FlightRunOptions final_run;
  final_run.record_samples = options.record_trajectory;
  final_run.stop = limits.answer;
  summary.flight = Simulate(summary.problem, final_run);
  summary.miss_distance = summary.flight.return_point.miss_distance;
  summary.constraint_violations = DescribeConstraintViolations(
      problem.optimization, best.evaluation, kConstraintSlack * options.return_tolerance_m);

  // The time limit binds if it ended a global start or a polish (or kept it from starting), or
  // cut one of the answer's flights.
  bool interrupted = false;
  const auto note = [&](StopReason why) {
    summary.time_limit_reached = summary.time_limit_reached || why == StopReason::kDeadline;
    interrupted = interrupted || why == StopReason::kInterrupt;
  };
  for (const auto& g : global) note(g.stopped_by);
  for (const Candidate& c : candidates) {
    note(c.stopped_by);
    if (c.evaluation.end_reason == FlightEndReason::kDeadlinePassed) note(StopReason::kDeadline);
  }
  if (summary.flight.end_reason == FlightEndReason::kDeadlinePassed) note(StopReason::kDeadline);
  bool forced = reporter.stopped();
  for (const auto& g : global) forced = forced || g.forced_stop;
  SetTermination(options, best, forced, interrupted, &summary);
  return summary;
}

}  // namespace

OptimizationSummary Optimize(const Problem& problem, const OptimizerOptions& options,
                             const DispersionSpec& dispersion, const FamilyOptions& family) {
  std::string error;
  if (!IsValidForOptimization(problem, dispersion, family, &error)) {
    throw std::invalid_argument("Optimize: " + error);
  }
  if (!options.IsValid(&error)) throw std::invalid_argument("Optimize: " + error);
  if (options.record_trajectory && !CanRecordSamples(problem.simulation, &error)) {
    throw std::invalid_argument("Optimize: " + error);
  }
  const OptimizationLimits limits(options);
  ProgressReporter reporter(options, limits);
  if (!problem.objective.robust) {
    OptimizationSummary summary = OptimizeNominal(problem, options, limits, reporter);
    internal::RunFamilyStage(problem, options, dispersion, family, limits, reporter, &summary);
    summary.wall_time_s = limits.ElapsedSeconds();
    return summary;
  }
  // First the throw that returns when thrown exactly (chosen from its family when prefer says
  // so), then the robust one beside it.
  Problem nominal_problem = problem;
  nominal_problem.objective.robust = false;
  OptimizationSummary summary = OptimizeNominal(nominal_problem, options, limits, reporter);
  internal::RunFamilyStage(nominal_problem, options, dispersion, family, limits, reporter,
                           &summary);
  if (summary.termination_type != TerminationType::kForcedStop &&
      summary.termination_type != TerminationType::kInterrupted) {
    summary.robust =
        internal::RunRobustStage(problem, options, dispersion, summary, limits, reporter);
    summary.time_limit_reached = summary.time_limit_reached || summary.robust->time_limit_reached;
    summary.threads_refused = std::max(summary.threads_refused, summary.robust->threads_refused);
    if (summary.robust->interrupted) {
      summary.termination_type = TerminationType::kInterrupted;
      summary.message = "interrupted during the robust stage; " + summary.message;
    } else if (summary.robust->time_limit_reached &&
               summary.termination_type == TerminationType::kConverged) {
      // The answer asked for is the robust throw: cut short, it is not an answer (its polish,
      // its flight or its comparison is unfinished), even though the nominal throw returns.
      summary.termination_type = TerminationType::kNoConvergence;
      const std::optional<double>& flight_limit = problem.simulation.max_wall_time;
      summary.message = fmt::format(
          "a time limit (optimize.max_time_s = {:g} s{}) passed during the robust stage, so the "
          "most forgiving throw is unfinished{}; for the nominal throw: {}",
          options.max_time_s,
          flight_limit ? fmt::format(", or simulation.max_wall_time_s = {:g} s", *flight_limit)
                       : std::string(),
          summary.robust->flight.WasStopped() ? " (its own flight was cut short)" : "",
          summary.message);
    }
  }
  summary.problem.objective.robust = true;
  summary.wall_time_s = limits.ElapsedSeconds();
  return summary;
}

}  // namespace boomerang
