// Event and sample bookkeeping of the flight integrator.
#include "boomerang/flight/flight_integrator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <vector>

#include "boomerang/core/units.h"
#include "boomerang/dispersion/dispersion_sampler.h"
#include "boomerang/flight/return_point_shift.h"
#include "boomerang/flight/simulation.h"
#include "simulated_clock.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// Output times are k * output_interval for every k, whatever the steps: with RK4 steps of 3 ms
// and samples every 1 ms no sample may fall between two steps.
TEST(FlightIntegrator, SamplesComeEveryOutputIntervalWithoutGaps) {
  Problem p = testing::PaperStandardProblem();
  p.simulation.integrator = IntegratorType::kRk4;
  p.simulation.time_step = 0.003;
  p.simulation.output_interval = 0.001;
  p.simulation.max_time = 0.5;
  const FlightResult r = Simulate(p);
  ASSERT_EQ(r.end_reason, FlightEndReason::kReachedMaxTime);
  ASSERT_EQ(r.samples.size(), 501u);
  // Sample k is at k * output_interval, the same product as here (NextSampleTime,
  // flight_integrator.h), and the last step ends at max_time exactly: equal in fact; 1e-12
  // keeps a margin.
  for (size_t k = 0; k < r.samples.size(); ++k) {
    EXPECT_NEAR(r.samples[k].time, 0.001 * static_cast<double>(k), 1e-12) << k;
  }
}

// No air, no spin, straight up: nothing limits the step but the step cap, and the apex, the
// pass back through the release point and the landing all happen within 2.2 s. The return must
// be found (miss 0 at t = 2 v / g), not lost inside one long step.
TEST(FlightIntegrator, AReturnIsFoundEvenWhenNothingLimitsTheStep) {
  Problem p = testing::PaperStandardProblem();
  p.environment.air_density = 0.0;
  p.throw_parameters.attitude_zxz.reset();
  p.throw_parameters.spin_rate = 0.0;
  p.throw_parameters.speed = 10.0;
  p.throw_parameters.elevation = kPi / 2;
  const FlightResult r = Simulate(p);
  ASSERT_EQ(r.return_point.kind, ReturnKind::kClosestApproach);
  // dopri5 flies the parabola to rounding: ~100 steps of 0.02 s leave ~1e-13 m in Z (below
  // 7 m), ~1e-14 s at 10 m/s, and the root is located to EventTimeWidth (flight_events.h,
  // ~3e-15 s); the miss is ~1e-13 m. 1e-9 keeps a wide margin on both.
  EXPECT_NEAR(r.return_point.time, 2.0 * 10.0 / p.environment.gravity, 1e-9);
  EXPECT_NEAR(r.return_point.miss_distance, 0.0, 1e-9);
}

// A run that blows up (RK4 far beyond its stability limit on a heavily damped body) ends with a
// reason and finite figures, instead of overflowing.
TEST(FlightIntegrator, ADivergingIntegrationEndsWithAReason) {
  Problem p = testing::PaperStandardProblem();
  p.throw_parameters.attitude_zxz.reset();
  p.boomerang.arm_length = 4.4;
  p.boomerang.arm_width = 1.87;
  p.boomerang.thickness = 0.55;
  p.aerodynamics.drag_coefficient = 10.0;
  p.environment.air_density = 1.8;
  p.throw_parameters.speed = 95.0;
  p.throw_parameters.spin_rate = -366.0;
  p.throw_parameters.release_height = 11.0;
  p.simulation.integrator = IntegratorType::kRk4;
  p.simulation.time_step = 0.0048;
  const FlightResult r = Simulate(p);
  EXPECT_EQ(r.end_reason, FlightEndReason::kNonFiniteState) << r.Message();
  EXPECT_TRUE(std::isfinite(r.return_point.ground_speed));
  EXPECT_TRUE(std::isfinite(r.max_height));
}

}  // namespace
}  // namespace boomerang

namespace boomerang {
namespace {

// A stop condition reaches into a flight within one check interval: on a clock that advances a
// second per reading, a deadline 3 s away passes at the third check; an interrupt raised before
// the flight ends it at the first. The progress callback sees every check, in order.
TEST(FlightIntegrator, AStopConditionEndsTheFlightWithinOneCheckInterval) {
  Problem p = testing::PaperStandardProblem();
  p.simulation.integrator = IntegratorType::kRk4;  // one right-hand side pass per step, no rejects
  p.simulation.time_step = 1e-4;
  testing::SimulatedClock clock(1.0);
  FlightRunOptions run;
  run.stop = StopCondition::After(clock, 3.0);  // reads the clock once: now 1 s, deadline 4 s
  std::vector<FlightProgress> seen;
  run.progress = [&](const FlightProgress& f) { seen.push_back(f); };
  const FlightResult r = Simulate(p, run);
  EXPECT_EQ(r.end_reason, FlightEndReason::kDeadlinePassed);
  EXPECT_NE(r.Message().find("wall-clock time limit"), std::string::npos) << r.Message();
  EXPECT_EQ(r.steps, 3 * FlightRunOptions::kStopCheckInterval);
  ASSERT_EQ(seen.size(), 3u);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].steps, static_cast<long>(k + 1) * FlightRunOptions::kStopCheckInterval);
    if (k > 0) {
      EXPECT_GT(seen[k].flight_time, seen[k - 1].flight_time);
    }
  }
  EXPECT_FALSE(r.IsPhysical());

  std::atomic<bool> interrupt{true};
  FlightRunOptions interrupted;
  interrupted.stop.interrupt = &interrupt;
  const FlightResult i = Simulate(p, interrupted);
  EXPECT_EQ(i.end_reason, FlightEndReason::kInterrupted);
  EXPECT_EQ(i.steps, FlightRunOptions::kStopCheckInterval);
  EXPECT_EQ(ToString(i.end_reason), "interrupted");
}

// simulation.max_wall_time bounds one Simulate call, on the caller's clock.
TEST(FlightIntegrator, MaxWallTimeBoundsOneFlight) {
  Problem p = testing::PaperStandardProblem();
  p.simulation.integrator = IntegratorType::kRk4;
  p.simulation.time_step = 1e-4;
  p.simulation.max_wall_time = 2.0;
  testing::SimulatedClock clock(1.0);
  FlightRunOptions run;
  run.stop.clock = &clock;  // no deadline of its own: only the problem's limit
  const FlightResult r = Simulate(p, run);
  EXPECT_EQ(r.end_reason, FlightEndReason::kDeadlinePassed);
  // Read at the start (t = 1, deadline 3) and at the checks t = 2, 3.
  EXPECT_EQ(r.steps, 2 * FlightRunOptions::kStopCheckInterval);
  p.simulation.max_wall_time.reset();
  EXPECT_TRUE(Simulate(p, run).IsPhysical());
}

// The blade-element loads pulse twice a turn, so where |P - C| turns at the far end it ripples
// by micrometres, and whether a step resolves a ripple depends on the tolerance. A ripple's dip is
// not the return (physics.md §9.5): with the rule, the return is the same event at any tolerance.
// Scattered sport V throws (one of these 40 dipped 20 m from the hand when flown at 1e-8, and not
// at 1e-4): their return times agree between the two tolerances to far better than the 0.05 s
// allowed (a centimetre of position error at ~10 m/s is a millisecond), while a ripple taken for
// the return moves it by seconds.
TEST(FlightIntegrator, TheReturnIsTheSameEventAtALooseAndATightTolerance) {
  const Problem sport_v = testing::LoadShippedProblem("sport_v.toml");
  const DispersionSpec scatter = testing::SportThrowersScatter();
  const FlightRunOptions to_return = ReturnPointOnly({});
  for (int k = 0; k < 40; ++k) {
    Problem tight = ScatteredProblem(sport_v, DrawScatter(scatter, /*seed=*/1, k));
    tight.simulation.integrator_tolerance = 1e-8;
    Problem loose = tight;
    loose.simulation.integrator_tolerance = 1e-4;
    const ReturnPoint a = Simulate(tight, to_return).return_point;
    const ReturnPoint b = Simulate(loose, to_return).return_point;
    EXPECT_EQ(a.kind, b.kind) << k;
    // Between the classes: the same event moves by the loose tolerance's error (its worst return
    // point over 1000 sport throws is 0.42 m off at ~10 m/s, 0.04 s; docs/dispersion.md), a
    // ripple taken for the return by seconds.
    EXPECT_NEAR(a.time, b.time, 0.05) << k;
  }
}

}  // namespace
}  // namespace boomerang
