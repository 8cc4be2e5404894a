// Properties over thousands of random throws, absurd ones included (no spin, spin backwards,
// 100 m/s, upside down, underground, 30 m/s of wind, boomerangs of 1 mm and of 5 m): every
// flight ends with a reason within its step budget, and nothing non-finite comes out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "boomerang/core/units.h"
#include "boomerang/flight/flight_events.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/objective/throw_objective.h"

namespace boomerang {
namespace {

// 2000 throws; BOOMERANG_PROPERTY_THROWS overrides it (the sanitizer pass of scripts/test uses
// 300: under ASan and UBSan at -O1 a flight costs thirty times as much).
int ThrowCount() {
  const char* value = std::getenv("BOOMERANG_PROPERTY_THROWS");
  return value != nullptr ? std::max(100, std::atoi(value)) : 2000;
}

Problem RandomProblem(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  Problem p;
  // Sizes from 1 mm to 5 m, log-uniform; chord below the 0.618 L at which G leaves the arms.
  p.boomerang.arm_length = std::exp(uniform(std::log(0.001), std::log(5.0)));
  p.boomerang.arm_width = p.boomerang.arm_length * uniform(0.02, 0.6);
  p.boomerang.thickness = p.boomerang.arm_width * uniform(0.01, 0.5);
  p.boomerang.areal_density = uniform(0.1, 50.0);
  p.aerodynamics.lift_coefficient = uniform(-3.0, 3.0);
  p.aerodynamics.drag_coefficient = uniform(0.0, 10.0);
  p.aerodynamics.lift_curve = u(rng) < 0.5 ? LiftCurve::kConstant : LiftCurve::kHess;
  p.environment.air_density = u(rng) < 0.1 ? 0.0 : uniform(0.0, 3.0);
  p.environment.gravity = uniform(0.0, 30.0);
  p.environment.wind_speed = u(rng) < 0.3 ? 0.0 : uniform(0.0, 30.0);
  p.environment.wind_from = uniform(-kPi, kPi);
  ThrowParameters& t = p.throw_parameters;
  t.release_height = uniform(-1.0, 50.0);  // some underground
  t.speed = u(rng) < 0.05 ? 0.0 : uniform(0.0, 100.0);
  t.elevation = uniform(-kPi / 2, kPi / 2);
  t.azimuth = uniform(-kPi, kPi);
  t.layover = uniform(-kPi, kPi);  // includes upside down
  t.spin_rate = u(rng) < 0.05 ? 0.0 : uniform(-1.0, 1.0) * RevPerSecondToRadPerSecond(100.0);
  t.spin_phase = uniform(-kPi, kPi);
  t.pitch = uniform(-kPi / 2, kPi / 2);
  p.simulation.integrator = u(rng) < 0.2 ? IntegratorType::kRk4 : IntegratorType::kDormandPrince5;
  p.simulation.time_step = uniform(1e-4, 5e-3);
  p.simulation.integrator_tolerance = std::pow(10.0, uniform(-10.0, -4.0));
  p.simulation.max_time = uniform(0.1, 10.0);
  p.simulation.output_interval = uniform(0.01, 0.5);
  p.simulation.max_steps = 50'000;  // the work bound under test
  return p;
}

TEST(Properties, EveryRandomFlightEndsWithAReasonAndFiniteFigures) {
  const int kThrows = ThrowCount();
  std::mt19937_64 rng(2026);
  int landed = 0, timed_out = 0, budget = 0, other = 0;
  for (int n = 0; n < kThrows; ++n) {
    const Problem p = RandomProblem(rng);
    std::string error;
    ASSERT_TRUE(IsValid(p, &error)) << error;
    const FlightResult r = Simulate(p);
    SCOPED_TRACE(::testing::Message() << "throw " << n << ": " << r.Message());
    EXPECT_FALSE(r.Message().empty());
    EXPECT_LE(r.steps + r.rejected_steps, p.simulation.max_steps);
    EXPECT_LE(r.flight_time, p.simulation.max_time);
    for (double v :
         {r.flight_time, r.max_height, r.max_range, r.outbound_range, r.return_point.time,
          r.return_point.miss_distance, r.return_point.ground_speed, r.return_point.airspeed}) {
      ASSERT_TRUE(std::isfinite(v));
    }
    ASSERT_TRUE(r.return_point.position.allFinite());
    for (const FlightSample& s : r.samples) {
      ASSERT_TRUE(s.state.allFinite()) << "t = " << s.time;
      // Every sample's quaternion is normalised as it is recorded (flight_integrator.h): |Q| is 1
      // to a few u, ~1e-15, which 1e-12 bounds with a margin.
      EXPECT_NEAR(s.state.segment<4>(6).norm(), 1.0, 1e-12);
    }
    if (r.landing_point) {
      // The landing time is bracketed to within EventTimeWidth of the last step (at most 20 ms):
      // Z is then within |V| times that width of 0, plus its rounding.
      const double speed = VelocityInertial(r.samples.empty() ? StateVector<double>::Zero().eval()
                                                              : r.samples.back().state)
                               .norm();
      EXPECT_NEAR((*r.landing_point)(2), 0.0,
                  (speed + 1.0) * internal::EventTimeWidth(0.02) + 1e-12)
          << "landing is located at Z = 0";
    }
    switch (r.end_reason) {
      case FlightEndReason::kLanded:
        ++landed;
        break;
      case FlightEndReason::kReachedMaxTime:
        ++timed_out;
        break;
      case FlightEndReason::kStepBudgetExhausted:
        ++budget;
        break;
      default:
        ++other;
        break;
    }
  }
  // The sample must exercise the common endings, or the test says nothing about them.
  EXPECT_GT(landed, kThrows / 10);
  EXPECT_GT(timed_out, kThrows / 20);
  EXPECT_GT(other, 0) << "released below ground at least sometimes";
}

TEST(Properties, TheObjectiveIsFiniteEverywhereInWideBounds) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    Problem p = RandomProblem(rng);
    if (p.throw_parameters.release_height <= 0.0) p.throw_parameters.release_height = 1.0;
    auto& b = p.optimization.bounds;
    b[static_cast<int>(ThrowParameter::kSpeed)] = ParameterBounds{0.0, 100.0};
    b[static_cast<int>(ThrowParameter::kSpinRate)] = ParameterBounds{-628.0, 628.0};
    b[static_cast<int>(ThrowParameter::kLayover)] = ParameterBounds{-kPi, kPi};
    p.optimization.max_height = 10.0;
    p.optimization.min_flight_time = 1.0;
    const ThrowObjective objective(p, p.simulation);
    // Free parameters in ThrowParameter order: speed, layover, spin rate.
    const double x[3] = {100.0 * u(rng), kPi * (2 * u(rng) - 1), 628.0 * (2 * u(rng) - 1)};
    const ObjectiveEvaluation e = objective.Evaluate(x);
    for (double r : e.residuals) ASSERT_TRUE(std::isfinite(r)) << n;
    ASSERT_TRUE(std::isfinite(e.cost));
  }
}

}  // namespace
}  // namespace boomerang
