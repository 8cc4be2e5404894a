// The family's time limit, interrupt and progress, on the optimizer's pieces (TimeBudget,
// SerialProgress): tracing stops at kTraceShareOfTimeLimit of the limit or at an interrupt; the
// members' dispersions at the limit or at an interrupt; their own flights (the figures reported)
// only at the limit, so that an interrupted family still reports its members. Internal to the
// tracer.
#ifndef BOOMERANG_FAMILY_FAMILY_LIMITS_H_
#define BOOMERANG_FAMILY_FAMILY_LIMITS_H_

#include "boomerang/core/stop_condition.h"
#include "boomerang/objective/progress_reporter.h"
#include "boomerang/objective/time_budget.h"
#include "boomerang/options/family_options.h"

namespace boomerang::internal {

struct FamilyLimits : TimeBudget {
  StopCondition trace;
  StopCondition members;
  StopCondition answer;

  explicit FamilyLimits(const FamilyOptions& o)
      : TimeBudget(o.clock, o.max_time_s),
        trace(StopAt(FamilyOptions::kTraceShareOfTimeLimit, o.interrupt)),
        members(StopAt(1.0, o.interrupt)),
        answer(StopAt(1.0, nullptr)) {}
};

class FamilyReporter {
 public:
  FamilyReporter(const FamilyOptions& o, const FamilyLimits& limits)
      : serial_(o.progress), limits_(limits) {}
  // Returns false once a stop was requested (by the callback, now or before).
  bool Report(FamilyStage stage, long members, long total, int curve) {
    return serial_.Report([&] {
      return FamilyProgress{stage, members, total, curve, limits_.ElapsedSeconds()};
    });
  }
  bool stopped() { return serial_.stopped(); }

 private:
  SerialProgress<FamilyProgress> serial_;
  const FamilyLimits& limits_;
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_FAMILY_FAMILY_LIMITS_H_
