// The optimizer's time budget (OptimizerOptions::max_time_s) and interrupt, as the stop
// conditions its stages run under. Internal to the optimizer.
//
// Searching and answering are bounded separately so that the limit holds as a whole: the
// searches (global stage, polish, robust polish) stop at kSearchShareOfTimeLimit of max_time_s,
// or at once on an interrupt; the flights that judge the candidates and fly the answer run on
// after an interrupt (the user asked for the best throw so far) but are cut at max_time_s itself.
#ifndef BOOMERANG_OBJECTIVE_OPTIMIZATION_LIMITS_H_
#define BOOMERANG_OBJECTIVE_OPTIMIZATION_LIMITS_H_

#include <algorithm>

#include "boomerang/core/clock.h"
#include "boomerang/core/stop_condition.h"
#include "boomerang/options/optimizer_options.h"

namespace boomerang::internal {

struct OptimizationLimits {
  const Clock* clock = nullptr;
  double start_s = 0.0;  // clock->Seconds() when Optimize began
  StopCondition search;  // the searches: deadline at the search share, and the interrupt
  StopCondition answer;  // the answer's flights: deadline at max_time_s, no interrupt

  explicit OptimizationLimits(const OptimizerOptions& options)
      : clock(options.clock != nullptr ? options.clock : &SteadyClock()),
        start_s(clock->Seconds()) {
    // An infinite limit stays infinite (no deadline); a finite one is capped so that a huge
    // value cannot lose the start time's digits.
    const double limit = std::min(options.max_time_s, 1e9);
    search.clock = answer.clock = clock;
    search.deadline_s = start_s + OptimizerOptions::kSearchShareOfTimeLimit * limit;
    answer.deadline_s = start_s + limit;
    search.interrupt = options.interrupt;
  }

  double ElapsedSeconds() const { return clock->Seconds() - start_s; }
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_OPTIMIZATION_LIMITS_H_
