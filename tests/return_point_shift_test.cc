// The shift of the return point between two throws (return_point_shift.h), which the
// dispersion's ranking of its sources and the family's forgiveness difference: what it flies,
// and when its two points are alike enough to be differenced.
#include "boomerang/flight/return_point_shift.h"

#include <gtest/gtest.h>

#include "boomerang/core/units.h"
#include "boomerang/flight/flight_run_options.h"
#include "boomerang/flight/simulation.h"
#include "simulated_clock.h"
#include "test_problems.h"

namespace boomerang {
namespace {

Problem WithSpeed(Problem p, double speed) {
  p.throw_parameters.speed = speed;
  return p;
}

// Thrown at the ground: it lands a few metres out within a fraction of a second.
Problem ThrownDown(Problem p, double elevation_deg) {
  p.throw_parameters.elevation = DegreesToRadians(elevation_deg);
  return p;
}

// A flight to the return point only ends at the whole flight's return point, recording nothing
// (the steps before it are the same), so the shift is, to the bit, the difference of the whole
// flights' return points; both closest approaches of physical flights, a comparable pair. A throw
// released below the ground on either side is not physical.
TEST(ReturnPointShift, IsTheDifferenceOfTheWholeFlightsReturnPoints) {
  const Problem p = testing::PaperStandardProblem();
  const FlightResult to_return = Simulate(p, ReturnPointOnly({}));
  EXPECT_EQ(to_return.end_reason, FlightEndReason::kStoppedAtReturn);
  EXPECT_TRUE(to_return.samples.empty());
  const Problem plus = WithSpeed(p, p.throw_parameters.speed + 0.1);
  const Problem minus = WithSpeed(p, p.throw_parameters.speed - 0.1);
  const FlightResult whole_plus = Simulate(plus);
  const FlightResult whole_minus = Simulate(minus);
  ASSERT_EQ(whole_plus.return_point.kind, ReturnKind::kClosestApproach);
  ASSERT_EQ(whole_minus.return_point.kind, ReturnKind::kClosestApproach);
  const ReturnPointShift s = FlyReturnPointShift(plus, minus, StopCondition{});
  EXPECT_EQ(s.shift, whole_plus.return_point.position - whole_minus.return_point.position);
  EXPECT_EQ(s.plus_kind, ReturnKind::kClosestApproach);
  EXPECT_EQ(s.minus_kind, ReturnKind::kClosestApproach);
  EXPECT_TRUE(s.physical);
  EXPECT_FALSE(s.stopped);
  EXPECT_TRUE(s.IsComparable());
  Problem below = p;
  below.throw_parameters.release_height = -0.1;
  EXPECT_FALSE(FlyReturnPointShift(p, below, {}).physical);
  EXPECT_FALSE(FlyReturnPointShift(below, p, {}).physical);
}

// A landing point against a closest approach: both flights physical, the shift finite, but no
// difference of one smooth function. Two landings are alike again.
TEST(ReturnPointShift, ALandingIsComparableOnlyWithALanding) {
  const Problem p = testing::PaperStandardProblem();
  const Problem down = ThrownDown(p, -30.0);
  const Problem steeper = ThrownDown(p, -40.0);
  ASSERT_EQ(Simulate(down).return_point.kind, ReturnKind::kLandedFirst);
  ASSERT_EQ(Simulate(steeper).return_point.kind, ReturnKind::kLandedFirst);
  const ReturnPointShift mixed = FlyReturnPointShift(p, down, StopCondition{});
  EXPECT_EQ(mixed.plus_kind, ReturnKind::kClosestApproach);
  EXPECT_EQ(mixed.minus_kind, ReturnKind::kLandedFirst);
  EXPECT_TRUE(mixed.physical);
  EXPECT_TRUE(mixed.shift.allFinite());
  EXPECT_FALSE(mixed.IsComparable());
  const ReturnPointShift landings = FlyReturnPointShift(down, steeper, StopCondition{});
  EXPECT_TRUE(landings.physical);
  EXPECT_TRUE(landings.IsComparable());
}

// A passed deadline cuts a flight short at its first check of the stop condition, after
// kStopCheckInterval steps. The throw at the ground lands before that, so only the other flight
// is stopped: one stopped flight makes the pair stopped, not physical and not comparable, on
// either side.
TEST(ReturnPointShift, OneFlightCutShortByTheStopConditionStopsThePair) {
  const Problem p = testing::PaperStandardProblem();
  const Problem down = ThrownDown(p, -30.0);
  testing::SimulatedClock clock;
  StopCondition passed;
  passed.clock = &clock;
  passed.deadline_s = clock.Peek() - 1.0;
  const FlightResult short_flight = Simulate(down, ReturnPointOnly(passed));
  ASSERT_EQ(short_flight.end_reason, FlightEndReason::kLanded);
  ASSERT_LT(short_flight.steps, FlightRunOptions::kStopCheckInterval);
  for (const bool stopped_first : {true, false}) {
    const ReturnPointShift s =
        stopped_first ? FlyReturnPointShift(p, down, passed) : FlyReturnPointShift(down, p, passed);
    EXPECT_TRUE(s.stopped) << stopped_first;
    EXPECT_FALSE(s.physical) << stopped_first;
    EXPECT_EQ(stopped_first ? s.plus_kind : s.minus_kind, ReturnKind::kEndedFirst);
    EXPECT_EQ(stopped_first ? s.minus_kind : s.plus_kind, ReturnKind::kLandedFirst);
    EXPECT_FALSE(s.IsComparable()) << stopped_first;
  }
}

}  // namespace
}  // namespace boomerang
