// Empirical orders of convergence on a full boomerang flight (the paper's standard throw, first
// second: about ten revolutions, lift, drag and gyroscopic coupling all active). Halving the step
// must divide the global error by 2^p, p = 4 for RK4 and 5 for Dormand-Prince; the dense output
// must keep order 4 between the steps.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "boomerang/flight/boomerang_dynamics.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/model/state.h"
#include "boomerang/model/throw_state.h"
#include "boomerang/ode/dormand_prince5.h"
#include "boomerang/ode/runge_kutta4.h"
#include "test_problems.h"

namespace boomerang {
namespace {

using State = StateVector<double>;
constexpr double kEndTime = 1.0;

struct FixedStepRun {
  State end;
  State mid_step;  // dense output half way through the last step
};

// Integrates with n fixed steps of either stepper, keeping every step whatever its error.
template <typename Stepper>
FixedStepRun Integrate(const BoomerangDynamics& dynamics, const State& x0, int n, Stepper stepper) {
  const auto sys = [&](const State& x, State* dxdt) { dynamics.operator()<double>(x, dxdt); };
  const double h = kEndTime / n;
  State x = x0, f;
  sys(x, &f);
  DenseSegment<double, kStateSize> segment;
  FixedStepRun run;
  for (int k = 0; k < n; ++k) {
    State x_new, f_new;
    (void)stepper.TryStep(sys, h, x, f, &x_new, &f_new);  // every step kept, whatever its error
    stepper.DenseOutput(k * h, h, x, x_new, f, f_new, &segment);
    x = x_new;
    f = f_new;
  }
  run.end = x;
  run.mid_step = segment.At(kEndTime - 0.5 * h);
  return run;
}

FixedStepRun Integrate(const BoomerangDynamics& dynamics, const State& x0, int n, bool rk4) {
  if (rk4) return Integrate(dynamics, x0, n, RungeKutta4<double, kStateSize>(kEndTime / n));
  return Integrate(dynamics, x0, n, DormandPrince5<double, kStateSize>(1.0));
}

State Reference(const Problem& p, double t) {
  Problem tight = p;
  tight.simulation.integrator_tolerance = 1e-14;
  tight.simulation.max_time = t;
  tight.simulation.output_interval = t;
  const FlightResult r = Simulate(tight);
  return r.samples.back().state;
}

double ObservedOrder(double coarse_error, double fine_error) {
  return std::log2(coarse_error / fine_error);
}

class IntegratorOrder : public ::testing::Test {
 protected:
  Problem problem_ = testing::PaperStandardProblem();
  BoomerangDynamics dynamics_{problem_.boomerang, problem_.aerodynamics, problem_.environment};
  State x0_ = InitialState(problem_.throw_parameters);

  // The observed orders between n, 2n and 4n fixed steps over [0, kEndTime].
  std::array<double, 2> ObservedOrders(int n, bool rk4) const {
    const State reference = Reference(problem_, kEndTime);
    double e[3];
    for (int k = 0; k < 3; ++k) {
      e[k] = (Integrate(dynamics_, x0_, n << k, rk4).end - reference).norm();
    }
    return {ObservedOrder(e[0], e[1]), ObservedOrder(e[1], e[2])};
  }
};

// Error constants vary by O(h) between refinements, so the observed order is the nominal one to
// within a few tenths once the steps resolve the spin (omega h <= 0.25 here).
TEST_F(IntegratorOrder, RungeKutta4IsFourthOrder) {
  const std::array<double, 2> orders = ObservedOrders(250, true);
  EXPECT_NEAR(orders[0], 4.0, 0.3);
  EXPECT_NEAR(orders[1], 4.0, 0.3);
}

// The sixth-order error term grows with the spin (omega h), so the asymptotic regime needs
// omega h <= 0.06: 1000 to 4000 steps per second at 63 rad/s. (The element-wise drag is C^2 only,
// where the point of flow reversal crosses a tip; those few steps stay below the fifth-order
// error at these step sizes.)
TEST_F(IntegratorOrder, DormandPrinceIsFifthOrder) {
  const std::array<double, 2> orders = ObservedOrders(1000, false);
  EXPECT_NEAR(orders[0], 5.0, 0.3);
  EXPECT_NEAR(orders[1], 5.0, 0.3);
}

// Between the steps: the continuous extensions (Hermite for RK4, Shampine's for DP5) are of order
// 4, so the error half way through a step falls by 16 per halving (for DP5 the fifth-order step
// error is smaller still, so the interpolant dominates).
TEST_F(IntegratorOrder, DenseOutputIsFourthOrderBetweenSteps) {
  for (bool rk4 : {true, false}) {
    double errors[3];
    const int counts[3] = {125, 250, 500};
    for (int k = 0; k < 3; ++k) {
      const int n = counts[k];
      const State reference = Reference(problem_, kEndTime - 0.5 * kEndTime / n);
      errors[k] = (Integrate(dynamics_, x0_, n, rk4).mid_step - reference).norm();
    }
    EXPECT_GE(ObservedOrder(errors[1], errors[2]), 3.7)
        << (rk4 ? "rk4 " : "dopri5 ") << errors[1] << " " << errors[2];
  }
}

// The two integrators reach the same flight. RK4's error at h/2 is estimated by Richardson from
// h and h/2, |q_h - q_{h/2}| / (2^4 - 1), for each quantity q; the observed order is 4 +- 0.3
// (above), which makes that estimate good to a factor 1.3, so twice it bounds RK4's error. dopri5
// at tolerance 1e-12 adds at most tolerance (1 + |q|) per step.
TEST_F(IntegratorOrder, Rk4WithSmallStepAgreesWithTightDopri5OnTheStandardFlight) {
  Problem rk4 = problem_;
  rk4.simulation.integrator = IntegratorType::kRk4;
  rk4.simulation.time_step = 2e-4;
  Problem rk4_half = rk4;
  rk4_half.simulation.time_step = 1e-4;
  Problem dopri = problem_;
  dopri.simulation.integrator_tolerance = 1e-12;
  const FlightResult a = Simulate(rk4), b = Simulate(rk4_half), c = Simulate(dopri);
  ASSERT_EQ(a.end_reason, FlightEndReason::kLanded);
  ASSERT_EQ(c.end_reason, FlightEndReason::kLanded);
  const auto expect_agreement = [&](double coarse, double fine, double dopri5, const char* what) {
    const double rk4_error = 2.0 * std::abs(coarse - fine) / 15.0;
    const double dopri5_error = static_cast<double>(c.steps) * 1e-12 * (1.0 + std::abs(dopri5));
    EXPECT_NEAR(fine, dopri5, rk4_error + dopri5_error) << what;
  };
  for (int i = 0; i < 2; ++i) {
    expect_agreement((*a.landing_point)(i), (*b.landing_point)(i), (*c.landing_point)(i),
                     "landing point");
  }
  expect_agreement(a.flight_time, b.flight_time, c.flight_time, "flight time");
  expect_agreement(a.max_height, b.max_height, c.max_height, "max height");
  // And the step is small enough to mean something: RK4 at 1e-4 s converged to 0.1 mm.
  EXPECT_LT((*b.landing_point - *a.landing_point).norm() / 15.0, 1e-4);
}

}  // namespace
}  // namespace boomerang
