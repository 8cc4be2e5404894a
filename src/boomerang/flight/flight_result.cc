#include "boomerang/flight/flight_result.h"

namespace boomerang {

std::string_view ToString(FlightEndReason reason) {
  switch (reason) {
    case FlightEndReason::kLanded:
      return "landed";
    case FlightEndReason::kReachedMaxTime:
      return "reached_max_time";
    case FlightEndReason::kStoppedAtReturn:
      return "stopped_at_return";
    case FlightEndReason::kReleasedBelowGround:
      return "released_below_ground";
    case FlightEndReason::kStepBudgetExhausted:
      return "step_budget_exhausted";
    case FlightEndReason::kStepSizeTooSmall:
      return "step_size_too_small";
    case FlightEndReason::kDeadlinePassed:
      return "deadline_passed";
    case FlightEndReason::kInterrupted:
      return "interrupted";
    case FlightEndReason::kNonFiniteState:
      return "non_finite_state";
  }
  return "unknown";
}

std::string_view ToString(ReturnKind kind) {
  switch (kind) {
    case ReturnKind::kClosestApproach:
      return "closest_approach";
    case ReturnKind::kLandedFirst:
      return "landed_first";
    case ReturnKind::kEndedFirst:
      return "ended_first";
  }
  return "unknown";
}

bool FlightResult::IsPhysical() const {
  return end_reason == FlightEndReason::kLanded || end_reason == FlightEndReason::kReachedMaxTime ||
         end_reason == FlightEndReason::kStoppedAtReturn;
}

}  // namespace boomerang
