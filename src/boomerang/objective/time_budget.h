// A run's time limit (max_time_s) on an injectable clock, and the stop conditions its parts run
// under: each part stops at its share of the limit, and on the interrupt when it is given one.
// The optimizer's limits (optimization_limits.h) and the family's (family/family_limits.h) are
// both made of it. Internal.
#ifndef BOOMERANG_OBJECTIVE_TIME_BUDGET_H_
#define BOOMERANG_OBJECTIVE_TIME_BUDGET_H_

#include <algorithm>
#include <atomic>

#include "boomerang/core/clock.h"
#include "boomerang/core/stop_condition.h"

namespace boomerang::internal {

struct TimeBudget {
  const Clock* clock = nullptr;
  double start_s = 0.0;  // clock->Seconds() when the run began
  double limit_s = 0.0;  // max_time_s, capped

  // `clock` null: the steady clock.
  TimeBudget(const Clock* run_clock, double max_time_s)
      : clock(run_clock != nullptr ? run_clock : &SteadyClock()),
        start_s(clock->Seconds()),
        // Capped at 1e9 s (30 years: no deadline in practice), so that an infinite or huge limit
        // cannot lose the start time's digits.
        limit_s(std::min(max_time_s, 1e9)) {}

  // A deadline at `share` of the limit; interrupted by `interrupt` (may be null: never).
  StopCondition StopAt(double share, const std::atomic<bool>* interrupt) const {
    StopCondition stop;
    stop.clock = clock;
    stop.deadline_s = start_s + share * limit_s;
    stop.interrupt = interrupt;
    return stop;
  }

  double ElapsedSeconds() const { return clock->Seconds() - start_s; }
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_TIME_BUDGET_H_
