// The optimizer's first stage: one NLopt global search over the free throw parameters.
#ifndef BOOMERANG_OBJECTIVE_GLOBAL_SEARCH_H_
#define BOOMERANG_OBJECTIVE_GLOBAL_SEARCH_H_

#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "boomerang/core/stop_condition.h"
#include "boomerang/objective/throw_objective.h"
#include "boomerang/options/optimizer_options.h"

namespace boomerang::internal {

// One improvement of a global search's best throw: after how many evaluations, and what it was.
struct GlobalImprovement {
  long evaluation = 0;
  double miss = 0.0;         // its flight's miss distance [m]
  double cost = 0.0;         // the objective's value
  std::vector<double> best;  // free parameter values
  bool operator==(const GlobalImprovement&) const = default;
};

struct GlobalSearchResult {
  std::vector<double> best;  // Free parameter values of the best throw seen.
  double best_cost = 0.0;
  double best_miss = 0.0;
  long evaluations = 0;
  std::string termination;   // NLopt's result, in NLopt's words ("maxeval_reached", ...).
  bool forced_stop = false;  // on_evaluation asked to stop
  // What `stop` ended it with (kNone: its own stopping rules did, or the budget).
  StopReason stopped_by = StopReason::kNone;
  // Every improvement in order, so that the search can be cut back to any evaluation count
  // (TruncateGlobalSearch) and its history merged with other starts'.
  std::vector<GlobalImprovement> improvements;
};

// Starts searched side by side share one of these: the fewest evaluations after which any start
// reached the stop value (OptimizerOptions::StopCost). Each start stops when it has made that many,
// and TruncateGlobalSearch then cuts every start back to exactly that many, so the results are
// those of starts run in lock step that all stop when the first one succeeds, whatever the
// threads' timing.
struct SharedStopEvaluation {
  std::atomic<long> evaluations{std::numeric_limits<long>::max()};
};

// Runs `options.global_algorithm` on the box [lower, upper] from `start` with the given budget
// and seed, until `stop` says so (checked before every evaluation; NLopt's own clock is not used,
// so that a simulated clock governs the search too). `on_evaluation(best_miss)` is called after
// every evaluation and returns false to stop the search. Objective values are always finite
// (ThrowObjective guarantees it). With `shared` (may be null), the search also stops once it has
// made shared->evaluations evaluations, and lowers that count to its own when it reaches the
// stop value.
GlobalSearchResult RunGlobalSearch(const ThrowObjective& objective, const OptimizerOptions& options,
                                   const std::vector<double>& lower,
                                   const std::vector<double>& upper, std::vector<double> start,
                                   long max_evaluations, const StopCondition& stop,
                                   std::uint64_t seed,
                                   const std::function<bool(double)>& on_evaluation,
                                   SharedStopEvaluation* shared = nullptr);

// Cuts a search back to its first `evaluations` evaluations: its best point, cost, miss and
// history as they were then (termination "another_start_returned"). No effect on a search that
// made no more than that.
void TruncateGlobalSearch(long evaluations, GlobalSearchResult* search);

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_GLOBAL_SEARCH_H_
