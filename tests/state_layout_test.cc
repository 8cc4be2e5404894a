// A model that declares a state block of its own (model/state.h's StateBlock) flies through
// both steppers of the flight integrator (flight/flight_integrator.h): what a dynamic-stall
// model's per-station states will need. The extra block here is chosen so that its exact
// solution is known: one state decays as exp(-t / tau), and one integrates V_Z, so that it must
// equal Z(t) - Z(0) whatever the stepper (every Runge-Kutta method keeps linear invariants).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "boomerang/flight/boomerang_dynamics.h"
#include "boomerang/flight/flight_integrator.h"
#include "boomerang/model/state.h"
#include "boomerang/model/throw_state.h"
#include "test_problems.h"

namespace boomerang {
namespace {

constexpr double kDecayTime = 0.5;  // tau [s]

// BoomerangDynamics with two more states: y0' = -y0 / tau and y1' = V_Z.
class DynamicsWithExtraBlock {
 public:
  static constexpr std::array<StateBlock, 3> kStateBlocks = {
      kBuiltInStateBlocks[0], kBuiltInStateBlocks[1], StateBlock{"test_extra", 2, 1.0}};
  static constexpr int kSize = StateSizeOf(kStateBlocks);
  template <typename T>
  using State = Eigen::Matrix<T, kSize, 1>;

  explicit DynamicsWithExtraBlock(const BoomerangDynamics& base) : base_(base) {}

  template <typename T>
  void operator()(const State<T>& x, State<T>* dxdt) const {
    StateVector<T> built_in = x.template head<kStateSize>(), rates;
    base_(built_in, &rates);
    dxdt->template head<kStateSize>() = rates;
    (*dxdt)(kStateSize) = -x(kStateSize) / kDecayTime;
    (*dxdt)(kStateSize + 1) = x(5);
  }

  double MechanicalEnergy(const StateVector<double>& x) const { return base_.MechanicalEnergy(x); }
  Eigen::Vector3d WindAt(double z) const { return base_.WindAt(z); }

 private:
  const BoomerangDynamics& base_;
};

static_assert(IsValidStateLayout(DynamicsWithExtraBlock::kStateBlocks));
// A layout that does not begin with the built-in blocks is refused at compile time.
static_assert(!IsValidStateLayout(std::array<StateBlock, 1>{StateBlock{"alone", 18, 1.0}}));
static_assert(!IsValidStateLayout(std::array<StateBlock, 3>{
    kBuiltInStateBlocks[0], kBuiltInStateBlocks[1], StateBlock{"empty", 0, 1.0}}));

Problem ShortBladeElementFlight(IntegratorType integrator) {
  Problem p = testing::AzumaVShapeProblem();
  p.simulation.integrator = integrator;
  p.simulation.integrator_tolerance = 1e-10;
  p.simulation.time_step = 1e-3;
  p.simulation.max_time = 2.0;
  return p;
}

struct ExtraBlockRun {
  FlightRun<double> built_in;
  FlightRun<double, DynamicsWithExtraBlock::kSize> extended;
};

ExtraBlockRun FlyBoth(const Problem& p, const std::vector<double>& state_times) {
  const BoomerangDynamics dynamics(p.boomerang, p.aerodynamics, p.environment);
  FlightRunOptions run;
  run.record_samples = false;
  run.state_times = state_times;
  const StateVector<double> x0 = InitialState(p.throw_parameters, p.boomerang.handedness);
  DynamicsWithExtraBlock::State<double> x0_extended;
  x0_extended << x0, 1.0, 0.0;
  ExtraBlockRun out;
  out.built_in = FlightIntegrator<double>(dynamics, p.CatchPoint(), p.simulation, run).Run(x0);
  const DynamicsWithExtraBlock extended(dynamics);
  out.extended =
      FlightIntegrator<double, DynamicsWithExtraBlock>(extended, p.CatchPoint(), p.simulation, run)
          .Run(x0_extended);
  return out;
}

std::vector<double> EveryTenthOfASecond(double until) {
  std::vector<double> times;
  for (int k = 0; k <= static_cast<int>(std::round(until / 0.1)); ++k) times.push_back(0.1 * k);
  return times;
}

// RK4 takes the same fixed steps with or without the extra block, and the built-in blocks do
// not read it: their flight is the same to the last bit.
TEST(StateLayout, AnExtraBlockLeavesTheBuiltInFlightUnchangedUnderRk4) {
  const Problem p = ShortBladeElementFlight(IntegratorType::kRk4);
  const ExtraBlockRun r = FlyBoth(p, EveryTenthOfASecond(p.simulation.max_time));
  ASSERT_EQ(r.built_in.states.size(), r.extended.states.size());
  ASSERT_GE(r.extended.states.size(), 5u);
  for (std::size_t k = 0; k < r.built_in.states.size(); ++k) {
    EXPECT_EQ(r.extended.states[k].head<kStateSize>(), r.built_in.states[k]) << "sample " << k;
  }
  EXPECT_EQ(r.extended.result.return_point.time, r.built_in.result.return_point.time);
  EXPECT_EQ(r.extended.result.steps, r.built_in.result.steps);
}

// Both steppers integrate the extra block with the flight: y1 = Z - Z(0) to rounding (a linear
// invariant of the equations, kept exactly by any Runge-Kutta method and by the Hermite and
// dopri5 dense outputs, which are linear in the stages), and y0 = exp(-t / tau) within the
// stepper's error: for RK4 its leading local error (h / tau)^5 / 120 per step of a
// unit-amplitude decay, summed over t / h steps, twice, plus a few units in the last place of
// |y0| <= 1 per step; for dopri5 the tolerance's bound: the error norm is an RMS over the N
// components, so one component may commit sqrt(N) tolerance (1 + |y|) <= 2 sqrt(N) tolerance
// per accepted step, summed over the steps (the dense output between step ends is of the same
// order, the local error's, and the sum over every step covers it).
TEST(StateLayout, BothSteppersIntegrateADeclaredBlockWithTheFlight) {
  for (IntegratorType integrator : {IntegratorType::kRk4, IntegratorType::kDormandPrince5}) {
    const Problem p = ShortBladeElementFlight(integrator);
    const ExtraBlockRun r = FlyBoth(p, EveryTenthOfASecond(p.simulation.max_time));
    const auto& states = r.extended.states;
    ASSERT_GE(states.size(), 5u) << static_cast<int>(integrator);
    const double z0 = states.front()(2);
    const double steps = static_cast<double>(r.extended.result.steps);
    const double h = p.simulation.time_step;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const double t = r.extended.state_times[k];
      // Rounding: a few units in the last place of the larger of |Z| and |y1| per step.
      const double rounding = 8.0 * steps * 2.3e-16 * (1.0 + std::abs(states[k](2)));
      EXPECT_NEAR(states[k](kStateSize + 1), states[k](2) - z0, rounding) << "t " << t;
      const double exact = std::exp(-t / kDecayTime);
      const double bound =
          integrator == IntegratorType::kRk4
              ? 2.0 * (t / h) * std::pow(h / kDecayTime, 5) / 120.0 + 4.0 * 2.2e-16 * steps
              : steps * p.simulation.integrator_tolerance * 2.0 *
                    std::sqrt(static_cast<double>(DynamicsWithExtraBlock::kSize));
      EXPECT_NEAR(states[k](kStateSize), exact, bound) << "t " << t;
    }
  }
}

// Under dopri5 the extra block joins the error norm, so the steps differ from the built-in
// flight's; both flights then agree within the sum of their global error bounds: each accepted
// step commits at most sqrt(N) tolerance (1 + |x|) in one component (the norm is an RMS over
// N), |x| the largest state component along the flight, measured.
TEST(StateLayout, UnderDopri5AnExtraBlockChangesTheFlightOnlyWithinTheTolerance) {
  const Problem p = ShortBladeElementFlight(IntegratorType::kDormandPrince5);
  const ExtraBlockRun r = FlyBoth(p, EveryTenthOfASecond(p.simulation.max_time));
  ASSERT_EQ(r.built_in.states.size(), r.extended.states.size());
  const double tolerance = p.simulation.integrator_tolerance;
  double largest = 0.0;
  for (const auto& x : r.extended.states) largest = std::max(largest, x.cwiseAbs().maxCoeff());
  const double bound = (static_cast<double>(r.built_in.result.steps) +
                        static_cast<double>(r.extended.result.steps)) *
                       tolerance * std::sqrt(static_cast<double>(DynamicsWithExtraBlock::kSize)) *
                       (1.0 + largest);
  for (std::size_t k = 0; k < r.built_in.states.size(); ++k) {
    EXPECT_LT((PositionInertial(r.extended.states[k].head<kStateSize>()) -
               PositionInertial(r.built_in.states[k]))
                  .norm(),
              bound)
        << "sample " << k;
  }
}

// A block's error scale enters the step control. The block here is a 10 Hz oscillation of
// amplitude 1e-3 (y0' = w y1, y1' = -w y0): at the steps the flight takes, its local error is
// far below tolerance (1 + |y|) but not below tolerance (1e-3 + |y|), so declared with a scale
// of 1e-3 it is held to an absolute error a thousand times smaller and takes more steps.
template <double kErrorScale>
class DynamicsWithOscillator {
 public:
  static constexpr std::array<StateBlock, 3> kStateBlocks = {
      kBuiltInStateBlocks[0], kBuiltInStateBlocks[1], StateBlock{"oscillator", 2, kErrorScale}};
  static constexpr double kRate = 2.0 * 3.141592653589793 * 10.0;  // [rad/s]

  explicit DynamicsWithOscillator(const BoomerangDynamics& base) : base_(base) {}

  template <typename T>
  void operator()(const Eigen::Matrix<T, kStateSize + 2, 1>& x,
                  Eigen::Matrix<T, kStateSize + 2, 1>* dxdt) const {
    StateVector<T> built_in = x.template head<kStateSize>(), rates;
    base_(built_in, &rates);
    dxdt->template head<kStateSize>() = rates;
    (*dxdt)(kStateSize) = kRate * x(kStateSize + 1);
    (*dxdt)(kStateSize + 1) = -kRate * x(kStateSize);
  }

  double MechanicalEnergy(const StateVector<double>& x) const { return base_.MechanicalEnergy(x); }
  Eigen::Vector3d WindAt(double z) const { return base_.WindAt(z); }

 private:
  const BoomerangDynamics& base_;
};

template <double kErrorScale>
long StepsWithOscillator(const Problem& p, const BoomerangDynamics& dynamics) {
  FlightRunOptions run;
  run.record_samples = false;
  Eigen::Matrix<double, kStateSize + 2, 1> x0;
  x0 << InitialState(p.throw_parameters, p.boomerang.handedness), 1e-3, 0.0;
  const DynamicsWithOscillator<kErrorScale> model(dynamics);
  return FlightIntegrator<double, DynamicsWithOscillator<kErrorScale>>(model, p.CatchPoint(),
                                                                       p.simulation, run)
      .Run(x0)
      .result.steps;
}

TEST(StateLayout, ASmallerErrorScaleMeansMoreSteps) {
  const Problem p = ShortBladeElementFlight(IntegratorType::kDormandPrince5);
  const BoomerangDynamics dynamics(p.boomerang, p.aerodynamics, p.environment);
  EXPECT_GT(StepsWithOscillator<1e-3>(p, dynamics), StepsWithOscillator<1.0>(p, dynamics));
}

// The requested times: kept in order, the first at release, none past the flight's end.
TEST(StateLayout, StatesAreKeptAtTheRequestedTimesOnly) {
  const Problem p = ShortBladeElementFlight(IntegratorType::kDormandPrince5);
  const BoomerangDynamics dynamics(p.boomerang, p.aerodynamics, p.environment);
  FlightRunOptions run;
  run.record_samples = false;
  run.state_times = {0.0, 0.25, 0.5, p.simulation.max_time + 1.0};
  const StateVector<double> x0 = InitialState(p.throw_parameters, p.boomerang.handedness);
  const FlightRun<double> r =
      FlightIntegrator<double>(dynamics, p.CatchPoint(), p.simulation, run).Run(x0);
  ASSERT_EQ(r.state_times, (std::vector<double>{0.0, 0.25, 0.5}));
  // The release state itself (its quaternion renormalised, so only position and velocity are
  // compared bit for bit).
  EXPECT_EQ(r.states[0].head<6>(), x0.head<6>());
  run.state_times = {0.5, 0.25};
  EXPECT_THROW(FlightIntegrator<double>(dynamics, p.CatchPoint(), p.simulation, run),
               std::invalid_argument);
}

}  // namespace
}  // namespace boomerang
