// Empirical orders of convergence on a full boomerang flight (the paper's standard throw, first
// second: about ten revolutions, lift, drag and gyroscopic coupling all active). Halving the step
// must divide the global error by 2^p, p = 4 for RK4 and 5 for Dormand-Prince; the dense output
// must keep order 4 between the steps.
#include <gtest/gtest.h>

#include <algorithm>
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

// The reference: dopri5 at tolerance 1e-14 and the number of steps it took, whose local errors
// (at most 1e-14 (1 + |x|) each, the tolerance's scaled norm) add up to at most steps 1e-14
// (1 + max|x|): the bound ReferenceError below.
struct ReferenceSolution {
  State state;
  double error_bound = 0.0;
};

ReferenceSolution Reference(const Problem& p, double t) {
  Problem tight = p;
  tight.simulation.integrator_tolerance = 1e-14;
  tight.simulation.max_time = t;
  tight.simulation.output_interval = t;
  const FlightResult r = Simulate(tight);
  double largest = 0.0;
  for (const FlightSample& s : r.samples)
    largest = std::max(largest, s.state.cwiseAbs().maxCoeff());
  return {r.samples.back().state,
          static_cast<double>(r.steps) * 1e-14 * (1.0 + largest) * std::sqrt(double(kStateSize))};
}

double ObservedOrder(double coarse_error, double fine_error) {
  return std::log2(coarse_error / fine_error);
}

// A method of order p has the global error e(h) = C h^p (1 + a h + b h^2 + ...). From the errors
// at h and h/2, e / h^p = C (1 + a h) gives C and a (the order's next term), and so the error at
// h/4 to first order; what is left is the next term, C b h^2 at most 3/16 of it in this
// extrapolation, bounded by C (a h)^2 (the terms falling geometrically: |b| h^2 <= (|a| h)^2).
// A method of another order misses the prediction by a factor of two or more. Each error is known
// to within the reference's bound e_ref, which moves e_k / h_k^p by e_ref / h_k^p: added. The
// observed orders log2(e(h) / e(h/2)) are printed beside. With at_least, only an error falling
// slower than order p fails (a method whose error mixes order p with a higher one that takes
// over as h shrinks, as dopri5's dense output does, falls faster).
void ExpectOrder(const std::array<double, 3>& errors, double reference_error, double order,
                 const char* what, bool at_least = false) {
  // e_k / h_k^p in units of h_0^p: e_k 2^(k p).
  const double scale[3] = {1.0, std::exp2(order), std::exp2(2.0 * order)};
  const double r0 = errors[0] * scale[0], r1 = errors[1] * scale[1], r2 = errors[2] * scale[2];
  const double constant = r1 - (r0 - r1);         // C, from r(h) = C + C a h at h and h/2
  const double a_h = (r0 - r1) / constant * 2.0;  // a h_0
  const double predicted = r1 - 0.5 * (r0 - r1);  // C (1 + a h_0 / 4)
  const double bound = 3.0 / 16.0 * std::abs(constant) * a_h * a_h +
                       reference_error * (scale[2] + 1.5 * scale[1] + 0.5 * scale[0]);
  EXPECT_LE(at_least ? r2 - predicted : std::abs(r2 - predicted), bound)
      << what << ": observed orders " << ObservedOrder(errors[0], errors[1]) << ", "
      << ObservedOrder(errors[1], errors[2]) << "; errors " << errors[0] << ", " << errors[1]
      << ", " << errors[2];
}

class IntegratorOrder : public ::testing::Test {
 protected:
  Problem problem_ = testing::PaperStandardProblem();
  BoomerangDynamics dynamics_{problem_.boomerang, problem_.aerodynamics, problem_.environment};
  State x0_ = InitialState(problem_.throw_parameters);

  // The errors of n, 2n and 4n fixed steps over [0, kEndTime], and the reference's bound.
  std::array<double, 3> Errors(int n, bool rk4, double* reference_error) const {
    const ReferenceSolution reference = Reference(problem_, kEndTime);
    *reference_error = reference.error_bound;
    std::array<double, 3> e;
    for (int k = 0; k < 3; ++k) {
      e[k] = (Integrate(dynamics_, x0_, n << k, rk4).end - reference.state).norm();
    }
    return e;
  }
};

// Once the steps resolve the spin (omega h <= 0.25 here).
TEST_F(IntegratorOrder, RungeKutta4IsFourthOrder) {
  double reference_error = 0.0;
  const std::array<double, 3> e = Errors(250, true, &reference_error);
  ExpectOrder(e, reference_error, 4.0, "rk4");
}

// The sixth-order error term grows with the spin (omega h), so the asymptotic regime needs
// omega h <= 0.06: 1000 to 4000 steps per second at 63 rad/s. (The element-wise drag is C^2 only,
// where the point of flow reversal crosses a tip; those few steps stay below the fifth-order
// error at these step sizes.)
TEST_F(IntegratorOrder, DormandPrinceIsFifthOrder) {
  double reference_error = 0.0;
  const std::array<double, 3> e = Errors(1000, false, &reference_error);
  ExpectOrder(e, reference_error, 5.0, "dopri5");
}

// Between the steps: the continuous extensions (Hermite for RK4, Shampine's for DP5) are of order
// 4, so the error half way through a step falls by 16 per halving (for DP5 the fifth-order step
// error is smaller still, and the mid-step error falls faster than order 4 as the fifth-order
// part takes over): at least order 4, with the same bound as above.
TEST_F(IntegratorOrder, DenseOutputIsFourthOrderBetweenSteps) {
  for (bool rk4 : {true, false}) {
    std::array<double, 3> errors;
    double reference_error = 0.0;
    const int counts[3] = {125, 250, 500};
    for (int k = 0; k < 3; ++k) {
      const int n = counts[k];
      const ReferenceSolution reference = Reference(problem_, kEndTime - 0.5 * kEndTime / n);
      reference_error = std::max(reference_error, reference.error_bound);
      errors[k] = (Integrate(dynamics_, x0_, n, rk4).mid_step - reference.state).norm();
    }
    ExpectOrder(errors, reference_error, 4.0, rk4 ? "rk4's dense output" : "dopri5's dense output",
                /*at_least=*/true);
  }
}

// The two integrators reach the same flight. RK4's error at h/2 is estimated by Richardson from
// h and h/2, |q_h - q_{h/2}| / (2^4 - 1), for each quantity q; the observed order is 4 within
// the change between refinements (above), which makes that estimate good to a factor 1.3, so
// twice it bounds RK4's error. dopri5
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
