// When work in progress must end early: a deadline on a clock, and a flag the caller raises to
// interrupt (the command line's Ctrl-C). Flights check it every few hundred steps, the searches
// at every evaluation, so that one long flight cannot overrun a limit. A plain value: copies
// share the clock and the flag, which are not owned and must outlive the work.
#ifndef BOOMERANG_CORE_STOP_CONDITION_H_
#define BOOMERANG_CORE_STOP_CONDITION_H_

#include <atomic>
#include <limits>
#include <string_view>

#include "boomerang/core/clock.h"

namespace boomerang {

enum class StopReason {
  kNone,
  kDeadline,   // clock->Seconds() reached deadline_s
  kInterrupt,  // *interrupt became true
};

// "none", "time_limit" or "interrupted", as the JSON reports say it.
constexpr std::string_view ToString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone:
      return "none";
    case StopReason::kDeadline:
      return "time_limit";
    case StopReason::kInterrupt:
      return "interrupted";
  }
  return "none";
}

struct StopCondition {
  const Clock* clock = nullptr;                                 // nullptr: no deadline
  double deadline_s = std::numeric_limits<double>::infinity();  // on `clock`
  const std::atomic<bool>* interrupt = nullptr;                 // nullptr: cannot be interrupted

  // The interrupt first: a user who pressed Ctrl-C asked for it, whatever the time.
  StopReason Check() const {
    if (interrupt != nullptr && interrupt->load(std::memory_order_relaxed)) {
      return StopReason::kInterrupt;
    }
    if (clock != nullptr && deadline_s < std::numeric_limits<double>::infinity() &&
        clock->Seconds() >= deadline_s) {
      return StopReason::kDeadline;
    }
    return StopReason::kNone;
  }
  bool ShouldStop() const { return Check() != StopReason::kNone; }

  // `seconds` from now on `clock` (infinite: no deadline), with the same interrupt flag.
  static StopCondition After(const Clock& clock, double seconds,
                             const std::atomic<bool>* interrupt = nullptr) {
    StopCondition stop;
    stop.clock = &clock;
    stop.deadline_s = clock.Seconds() + seconds;
    stop.interrupt = interrupt;
    return stop;
  }
};

}  // namespace boomerang

#endif  // BOOMERANG_CORE_STOP_CONDITION_H_
