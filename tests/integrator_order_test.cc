// Empirical orders of convergence on a full boomerang flight (the paper's standard throw, first
// second: about ten revolutions, lift, drag and gyroscopic coupling all active). Halving the step
// must divide the global error by 2^p, p = 4 for RK4 and 5 for Dormand-Prince; the dense output
// must keep order 4 between the steps.
#include <gtest/gtest.h>

#include <cmath>

#include "boomerang/boomerang_dynamics.h"
#include "boomerang/dormand_prince5.h"
#include "boomerang/runge_kutta4.h"
#include "boomerang/simulation.h"
#include "boomerang/throw_state.h"
#include "test_problems.h"

namespace boomerang {
namespace {

using State = StateVector<double>;
constexpr double kEndTime = 1.0;

struct FixedStepRun {
  State end;
  State mid_step;  // dense output half way through the last step
  State at_last_step_start;
};

// Integrates with n fixed steps; `method` picks RK4 or Dormand-Prince (every step accepted).
FixedStepRun Integrate(const BoomerangDynamics& dynamics, const State& x0, int n, bool rk4) {
  const auto sys = [&](const State& x, State* dxdt) { dynamics.operator()<double>(x, dxdt); };
  const double h = kEndTime / n;
  State x = x0, f;
  sys(x, &f);
  DenseSegment<double, kStateSize> segment;
  FixedStepRun run;
  DormandPrince5<double, kStateSize> dopri5;
  for (int k = 0; k < n; ++k) {
    run.at_last_step_start = x;
    const State x_start = x, f_start = f;
    if (rk4) {
      RungeKutta4<double, kStateSize>().Step(sys, h, &x, &f);
      segment.SetHermite(k * h, h, x_start, x, f_start, f);
    } else {
      State x_new, f_new;
      dopri5.TryStep(sys, h, 1.0, x, f, &x_new, &f_new);
      dopri5.DenseOutput(k * h, h, x, x_new, f_new, &segment);
      x = x_new;
      f = f_new;
    }
  }
  run.end = x;
  run.mid_step = segment.At(kEndTime - 0.5 * h);
  return run;
}

State Reference(const Problem& p, double t) {
  Problem tight = p;
  tight.simulation.tolerance = 1e-14;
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
};

// Error constants vary by O(h) between refinements, so the observed order is the nominal one to
// within a few tenths once the steps resolve the spin (omega h <= 0.25 here).
TEST_F(IntegratorOrder, RungeKutta4IsFourthOrder) {
  const State reference = Reference(problem_, kEndTime);
  const double e1 = (Integrate(dynamics_, x0_, 250, true).end - reference).norm();
  const double e2 = (Integrate(dynamics_, x0_, 500, true).end - reference).norm();
  const double e3 = (Integrate(dynamics_, x0_, 1000, true).end - reference).norm();
  EXPECT_NEAR(ObservedOrder(e1, e2), 4.0, 0.3) << e1 << " " << e2;
  EXPECT_NEAR(ObservedOrder(e2, e3), 4.0, 0.3) << e2 << " " << e3;
}

// The sixth-order error term grows with the spin (omega h), so the asymptotic regime needs
// omega h <= 0.06: 1000 to 4000 steps per second at 63 rad/s. (The element-wise drag is C^2 only,
// where the point of flow reversal crosses a tip; those few steps stay below the fifth-order
// error at these step sizes.)
TEST_F(IntegratorOrder, DormandPrinceIsFifthOrder) {
  const State reference = Reference(problem_, kEndTime);
  const double e1 = (Integrate(dynamics_, x0_, 1000, false).end - reference).norm();
  const double e2 = (Integrate(dynamics_, x0_, 2000, false).end - reference).norm();
  const double e3 = (Integrate(dynamics_, x0_, 4000, false).end - reference).norm();
  EXPECT_NEAR(ObservedOrder(e1, e2), 5.0, 0.3) << e1 << " " << e2;
  EXPECT_NEAR(ObservedOrder(e2, e3), 5.0, 0.3) << e2 << " " << e3;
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

// The two integrators reach the same flight. RK4's own error at step h is estimated by
// Richardson from h and h/2 (|x_h - x_{h/2}| * 16/15); the agreement with dopri5 at 1e-12 must
// be within that estimate plus dopri5's own error.
TEST_F(IntegratorOrder, Rk4WithSmallStepAgreesWithTightDopri5OnTheStandardFlight) {
  Problem rk4 = problem_;
  rk4.simulation.integrator = IntegratorType::kRk4;
  rk4.simulation.time_step = 2e-4;
  Problem rk4_half = rk4;
  rk4_half.simulation.time_step = 1e-4;
  Problem dopri = problem_;
  dopri.simulation.tolerance = 1e-12;
  const FlightResult a = Simulate(rk4), b = Simulate(rk4_half), c = Simulate(dopri);
  ASSERT_EQ(a.end_reason, FlightEndReason::kLanded);
  ASSERT_EQ(c.end_reason, FlightEndReason::kLanded);
  const double richardson = (*b.landing_point - *a.landing_point).norm() / 15.0;
  EXPECT_LT(richardson, 1e-4) << "RK4 at 1e-4 s should be converged to 0.1 mm";
  EXPECT_NEAR((*b.landing_point - *c.landing_point).norm(), 0.0, 4.0 * richardson + 1e-6);
  EXPECT_NEAR(b.flight_time, c.flight_time, 1e-5);
  EXPECT_NEAR(b.max_height, c.max_height, 1e-5);
}

}  // namespace
}  // namespace boomerang
