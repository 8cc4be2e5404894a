// The optimizer's time budget (OptimizerOptions::max_time_s) and interrupt, as the stop
// conditions its stages run under. Internal to the optimizer.
//
// Searching and answering are bounded separately so that the limit holds as a whole: the
// searches (global stage, polish, robust polish) stop at kSearchShareOfTimeLimit of max_time_s,
// or at once on an interrupt; the flights that judge the candidates and fly the answer run on
// after an interrupt (the user asked for the best throw so far) but are cut at max_time_s itself.
#ifndef BOOMERANG_OBJECTIVE_OPTIMIZATION_LIMITS_H_
#define BOOMERANG_OBJECTIVE_OPTIMIZATION_LIMITS_H_

#include "boomerang/core/stop_condition.h"
#include "boomerang/objective/time_budget.h"
#include "boomerang/options/optimizer_options.h"

namespace boomerang::internal {

struct OptimizationLimits : TimeBudget {
  StopCondition search;  // the searches: deadline at the search share, and the interrupt
  StopCondition answer;  // the answer's flights: deadline at max_time_s, no interrupt

  explicit OptimizationLimits(const OptimizerOptions& options)
      : TimeBudget(options.clock, options.max_time_s),
        search(StopAt(OptimizerOptions::kSearchShareOfTimeLimit, options.interrupt)),
        answer(StopAt(1.0, nullptr)) {}
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_OPTIMIZATION_LIMITS_H_
