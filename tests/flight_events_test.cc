// The event functions, their watcher and the derivative of an event's time
// (flight/flight_events.h), on states built by hand so that every root is known exactly.
#include "boomerang/flight/flight_events.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

namespace boomerang {
namespace {

using internal::EventKind;
using internal::EventWatcher;
using internal::LocatedEvent;

// A state at height z rising at vz, 1 m along X and moving along it at 1 m/s (so that the range
// peak function X V_X + Y V_Y = 1 stays away from zero), level attitude.
StateVector<double> StateAt(double z, double vz) {
  StateVector<double> x = StateVector<double>::Zero();
  x(0) = 1.0;
  x(3) = 1.0;
  x(2) = z;
  x(5) = vz;
  x(6) = 1.0;
  return x;
}

// The segment that interpolates linearly between x0 at t0 and x1 at t0 + h: its roots are those
// of straight lines, which the bracketing locator finds to its width (EventTimeWidth).
DenseSegment<double, kStateSize> Linear(double t0, double h, const StateVector<double>& x0,
                                        const StateVector<double>& x1) {
  DenseSegment<double, kStateSize> s;
  s.t0 = t0;
  s.h = h;
  s.r1 = x0;
  s.r2 = x1 - x0;
  s.r3.setZero();
  s.r4.setZero();
  s.r5.setZero();
  return s;
}

const auto kNoDerivative = [] {
  ADD_FAILURE() << "the slope is only needed for a function that starts at zero";
  return StateVector<double>::Zero().eval();
};

// Touching zero at a step's end keeps the previous sign: no crossing then, and the crossing
// through that zero is counted once, in the next step, at the zero itself.
TEST(EventWatcher, AnExactZeroAtAStepEndIsCrossedOnceInTheNextStep) {
  const Eigen::Vector3d catch_point(10.0, 0.0, 0.0);
  EventWatcher watcher;
  watcher.Start(StateAt(1.0, -1.0), catch_point, kNoDerivative);
  EXPECT_FALSE(watcher.Crossed(StateAt(0.0, -1.0)));
  watcher.Advance();
  ASSERT_TRUE(watcher.Crossed(StateAt(-1.0, -1.0)));
  LocatedEvent events[internal::kEventCount];
  const int count =
      watcher.Locate(Linear(1.0, 1.0, StateAt(0.0, -1.0), StateAt(-1.0, -1.0)), 1.0, 2.0, events);
  ASSERT_EQ(count, 1);
  EXPECT_EQ(events[0].kind, EventKind::kGround);
  EXPECT_EQ(events[0].sign_before, 1.0);
  // The zero is the step's start, inside the locator's last bracket, which is no wider than
  // EventTimeWidth(h) (flight_events.h) and one of whose ends is returned.
  EXPECT_NEAR(events[0].time, 1.0, internal::EventTimeWidth(1.0));
  EXPECT_FALSE(watcher.Crossed(StateAt(-2.0, -1.0))) << "the crossing was consumed";
}

// Two crossings in one step come back in time order, each at its line's root.
TEST(EventWatcher, LocatesTheCrossingsOfAStepInTimeOrder) {
  const Eigen::Vector3d catch_point(10.0, 0.0, 0.0);
  // Z from 0.3 to -0.7 (root at 0.3 of the step), V_Z from 0.7 to -0.3 (root at 0.7).
  const StateVector<double> x0 = StateAt(0.3, 0.7), x1 = StateAt(-0.7, -0.3);
  EventWatcher watcher;
  watcher.Start(x0, catch_point, kNoDerivative);
  ASSERT_TRUE(watcher.Crossed(x1));
  LocatedEvent events[internal::kEventCount];
  const int count = watcher.Locate(Linear(2.0, 0.5, x0, x1), 2.0, 2.5, events);
  // The distance rate to C, (X - 10) V_X + Z V_Z, stays negative.
  ASSERT_EQ(count, 2);
  // The apex is watched before the ground (EventKind's order), so time order puts it second.
  EXPECT_EQ(events[0].kind, EventKind::kGround);
  EXPECT_NEAR(events[0].time, 2.0 + 0.3 * 0.5, internal::EventTimeWidth(0.5));
  EXPECT_EQ(events[1].kind, EventKind::kApex);
  EXPECT_NEAR(events[1].time, 2.0 + 0.7 * 0.5, internal::EventTimeWidth(0.5));
}

// A function that starts at exactly zero takes its slope's sign: the distance rate when the
// catch point is the release point and the throw moves away (slope |V0|² > 0).
TEST(EventWatcher, AFunctionStartingAtZeroTakesItsSlopesSign) {
  StateVector<double> x = StateAt(1.5, 0.0);
  x(3) = 20.0;  // V_X
  const Eigen::Vector3d release = x.segment<3>(0);
  StateVector<double> f = StateVector<double>::Zero();
  f.segment<3>(0) = x.segment<3>(3);
  int asked = 0;
  EventWatcher watcher;
  watcher.Start(x, release, [&] {
    ++asked;
    return f;
  });
  EXPECT_EQ(asked, 2) << "once for each function at zero: the distance rate and the apex (V_Z = 0)";
  // Moving away a step later: (P - C)·V > 0, no crossing.
  StateVector<double> later = x;
  later(0) += 0.2;
  EXPECT_FALSE(watcher.Crossed(later));
}

// The same with a negative slope: V_Z = 0 at release but falling (A_Z = -g), so V_Z starts
// negative; falling on is no apex, and rising later is a crossing from - to +.
TEST(EventWatcher, AFunctionStartingAtZeroWithANegativeSlopeStartsNegative) {
  StateVector<double> x = StateAt(1.5, 0.0);
  StateVector<double> f = StateVector<double>::Zero();
  f.segment<3>(0) = x.segment<3>(3);
  f(5) = -9.81;
  EventWatcher watcher;
  watcher.Start(x, Eigen::Vector3d(10.0, 0.0, 0.0), [&] { return f; });
  EXPECT_FALSE(watcher.Crossed(StateAt(1.4, -0.5))) << "falling from V_Z = 0 is no apex";
  watcher.Advance();
  ASSERT_TRUE(watcher.Crossed(StateAt(1.45, 0.5)));
  LocatedEvent events[internal::kEventCount];
  const int count =
      watcher.Locate(Linear(0.1, 0.1, StateAt(1.4, -0.5), StateAt(1.45, 0.5)), 0.1, 0.2, events);
  ASSERT_EQ(count, 1);
  EXPECT_EQ(events[0].kind, EventKind::kApex);
  EXPECT_EQ(events[0].sign_before, -1.0);
  // A straight line's root, located to EventTimeWidth(h) (flight_events.h); the line's own
  // rounding moves it by a few ulp of 0.15 (~3e-17), inside that width's 1e-15 floor.
  EXPECT_NEAR(events[0].time, 0.15, internal::EventTimeWidth(0.1));
}

// The return counts once the distance has fallen by kReturnDistanceDrop of the largest peak.
TEST(ReturnRule, ACloseApproachCountsOnlyOnceTheDistanceHasFallenEnough) {
  const double peak = 20.0;
  EXPECT_FALSE(internal::CountsAsReturn(peak * (1.0 - 0.5 * internal::kReturnDistanceDrop), peak));
  EXPECT_TRUE(internal::CountsAsReturn(peak * (1.0 - 2.0 * internal::kReturnDistanceDrop), peak));
}

// At a landing located in double, the state at the moving landing time stays on the ground to
// first order: a height that grows with a parameter p (dZ/dp = 1) while falling at v gives
// dt*/dp = 1/v, and the corrected height's derivative 1 - v (1/v) = 0.
TEST(MovingEventTime, TheCorrectedLandingStateStaysOnTheGround) {
  using J = ceres::Jet<double, 1>;
  const double v = 4.0;
  StateVector<J> x;
  for (int i = 0; i < kStateSize; ++i) x(i) = J(StateAt(0.0, -v)(i));
  x(2) = J(0.0, 0);  // Z = 0 + 1·dp
  StateVector<double> slope = StateVector<double>::Zero();
  slope(2) = -v;
  slope(5) = -9.81;
  const Vector3<J> catch_point(J(0.0), J(0.0), J(1.5));
  J delta;
  const StateVector<J> corrected =
      internal::StateAtMovingEventTime(EventKind::kGround, x, slope, catch_point, &delta);
  EXPECT_DOUBLE_EQ(delta.v[0], 1.0 / v);
  EXPECT_EQ(corrected(2).v[0], 0.0);
  EXPECT_DOUBLE_EQ(corrected(5).v[0], -9.81 / v) << "V_Z moves by A dt*";
}

}  // namespace
}  // namespace boomerang
