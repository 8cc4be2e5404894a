#include "boomerang/flight/flight_result.h"

#include <fmt/format.h>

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

bool FlightResult::WasStopped() const {
  return end_reason == FlightEndReason::kDeadlinePassed ||
         end_reason == FlightEndReason::kInterrupted;
}

std::string FlightResult::Message() const {
  switch (end_reason) {
    case FlightEndReason::kLanded:
      return fmt::format("landed after {:.2f} s", flight_time);
    case FlightEndReason::kReachedMaxTime:
      return fmt::format("still flying at the time limit of {:.2f} s", flight_time);
    case FlightEndReason::kStoppedAtReturn:
      return fmt::format("stopped at the return point after {:.2f} s", flight_time);
    case FlightEndReason::kReleasedBelowGround:
      return "released at or below the ground (release_height must be positive)";
    case FlightEndReason::kStepBudgetExhausted:
      return fmt::format("gave up after {} integrator steps at t = {:.3f} s (simulation.max_steps)",
                         steps + rejected_steps, flight_time);
    case FlightEndReason::kStepSizeTooSmall:
      return fmt::format(
          "the step size collapsed at t = {:.3f} s: the motion is too violent "
          "to integrate",
          flight_time);
    case FlightEndReason::kDeadlinePassed:
      return fmt::format("stopped at t = {:.3f} s of flight: the wall-clock time limit passed",
                         flight_time);
    case FlightEndReason::kInterrupted:
      return fmt::format("interrupted at t = {:.3f} s of flight", flight_time);
    case FlightEndReason::kNonFiniteState:
      return fmt::format(
          "the integration diverged (the state became non-finite or absurdly "
          "large) after t = {:.3f} s",
          flight_time);
  }
  return "";
}

}  // namespace boomerang
