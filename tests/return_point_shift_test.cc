// The shift of the return point between two throws (return_point_shift.h), which the
// dispersion's ranking of its sources and the family's forgiveness difference: what it flies,
// and when its two points are alike enough to be differenced.
#include "boomerang/flight/return_point_shift.h"

#include <gtest/gtest.h>

#include <atomic>

#include "boomerang/core/units.h"
#include "boomerang/flight/simulation.h"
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

// Stopping at the return point changes nothing before it: the shift is, to the bit, the
// difference of the whole flights' return points, and both are closest approaches of physical
// flights.
TEST(ReturnPointShift, IsTheDifferenceOfTheWholeFlightsReturnPoints) {
  const Problem p = testing::PaperStandardProblem();
  const Problem plus = WithSpeed(p, p.throw_parameters.speed + 0.1);
  const Problem minus = WithSpeed(p, p.throw_parameters.speed - 0.1);
  const ReturnPointShift s = FlyReturnPointShift(plus, minus, StopCondition{});
  const FlightResult whole_plus = Simulate(plus);
  const FlightResult whole_minus = Simulate(minus);
  ASSERT_EQ(whole_plus.return_point.kind, ReturnKind::kClosestApproach);
  ASSERT_EQ(whole_minus.return_point.kind, ReturnKind::kClosestApproach);
  EXPECT_EQ(s.shift, whole_plus.return_point.position - whole_minus.return_point.position);
  EXPECT_EQ(s.plus_kind, ReturnKind::kClosestApproach);
  EXPECT_EQ(s.minus_kind, ReturnKind::kClosestApproach);
  EXPECT_TRUE(s.physical);
  EXPECT_FALSE(s.stopped);
  EXPECT_TRUE(s.IsComparable());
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

// An interrupt (or a passed deadline) cuts both flights short: stopped, not physical, and the
// last states are no return points.
TEST(ReturnPointShift, FlightsCutShortByTheStopConditionAreStoppedAndNotComparable) {
  const Problem p = testing::PaperStandardProblem();
  std::atomic<bool> interrupted{true};
  StopCondition stop;
  stop.interrupt = &interrupted;
  const ReturnPointShift s = FlyReturnPointShift(p, WithSpeed(p, 20.0), stop);
  EXPECT_TRUE(s.stopped);
  EXPECT_FALSE(s.physical);
  EXPECT_EQ(s.plus_kind, ReturnKind::kEndedFirst);
  EXPECT_EQ(s.minus_kind, ReturnKind::kEndedFirst);
  EXPECT_FALSE(s.IsComparable());
}

}  // namespace
}  // namespace boomerang
