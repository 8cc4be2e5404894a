// Conservation laws and analytic cases of the equations of motion.
#include "boomerang/flight/boomerang_dynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "boomerang/core/units.h"
#include "boomerang/flight/flight_integrator.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/model/state.h"
#include "boomerang/model/throw_state.h"
#include "test_problems.h"

namespace boomerang {
namespace {

using testing::PaperStandardProblem;
using testing::TorqueFreeProblem;

// The averaged model's table is shared between dynamics built from equal settings (a
// dispersion's samples build it once) and built anew when any setting it is built from differs:
// its cache compares the shape, the aerodynamics and the density field by field.
TEST(BoomerangDynamics, TheAveragedTableIsSharedExactlyWhenItsSettingsAreEqual) {
  Problem p = testing::AzumaVShapeProblem();
  p.aerodynamics.model = AerodynamicModel::kAveraged;
  const auto table = [](const Problem& q) {
    return SharedAveragedLoadTable(q.boomerang, q.aerodynamics, q.environment.air_density);
  };
  const auto first = table(p);
  EXPECT_EQ(table(p), first) << "equal settings share one table";
  Problem scaled = p;
  scaled.aerodynamics.lift_scale = 1.1;
  EXPECT_NE(table(scaled), first);
  Problem coned = p;
  coned.boomerang.coning = DegreesToRadians(2.0);
  EXPECT_NE(table(coned), first);
  Problem thinner_air = p;
  thinner_air.environment.air_density = 1.0;
  EXPECT_NE(table(thinner_air), first);
}

// With no aerodynamics and no gravity, kinetic energy and the inertial angular momentum about G
// are invariants. dopri5's error per step is about tolerance * |x|, so after N steps of 10 s the
// drift is at most N * tolerance ~ 1e4 * 1e-13 = 1e-9, within the required 1e-8.
TEST(BoomerangDynamics, TorqueFreeBodyConservesEnergyAndAngularMomentum) {
  Problem p = TorqueFreeProblem();
  p.simulation.integrator_tolerance = 1e-13;
  p.simulation.max_time = 10.0;
  p.simulation.output_interval = 0.05;
  // A tumbling start: rates on all three axes, so the motion is not a steady spin.
  p.throw_parameters.spin_rate = 40.0;
  const BoomerangDynamics dynamics(p.boomerang, p.aerodynamics, p.environment);
  StateVector<double> x0 = InitialState(p.throw_parameters);
  OmegaBody(x0) = Eigen::Vector3d(7.0, -4.0, 40.0);
  FlightIntegrator<double> integrator(dynamics, p.CatchPoint(), p.simulation, {});
  const FlightResult r = integrator.Run(x0).result;
  ASSERT_EQ(r.end_reason, FlightEndReason::kReachedMaxTime);
  const double e0 = dynamics.KineticEnergy(x0);
  const Eigen::Vector3d h0 = dynamics.AngularMomentumInertial(x0);
  double worst_energy = 0.0, worst_momentum = 0.0;
  for (const FlightSample& s : r.samples) {
    worst_energy = std::max(worst_energy, std::abs(dynamics.KineticEnergy(s.state) - e0) / e0);
    worst_momentum = std::max(worst_momentum,
                              (dynamics.AngularMomentumInertial(s.state) - h0).norm() / h0.norm());
  }
  EXPECT_LE(worst_energy, 1e-8);
  EXPECT_LE(worst_momentum, 1e-8);
  // 10 s at 0.05 s is 201 samples with the release: more than 150 says the run was checked over
  // its whole length, not cut short.
  EXPECT_GT(r.samples.size(), 150u);
}

// Spin about the intermediate principal axis is unstable (the tennis-racket theorem): a small
// perturbation grows until the rate about that axis reverses. About the largest axis (z, the
// boomerang's normal) the same perturbation stays small.
TEST(BoomerangDynamics, IntermediateAxisTumblesAndMajorAxisIsStable) {
  Problem p = TorqueFreeProblem();
  p.simulation.max_time = 20.0;
  p.simulation.integrator_tolerance = 1e-11;
  const BoomerangDynamics dynamics(p.boomerang, p.aerodynamics, p.environment);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(dynamics.inertia_body());
  const Eigen::Vector3d minor = eigen.eigenvectors().col(0);
  const Eigen::Vector3d intermediate = eigen.eigenvectors().col(1);
  const Eigen::Vector3d major = eigen.eigenvectors().col(2);

  auto rate_about = [&](const Eigen::Vector3d& axis, const Eigen::Vector3d& perturbation_axis) {
    StateVector<double> x0 = InitialState(p.throw_parameters);
    OmegaBody(x0) = 10.0 * axis + 1e-3 * perturbation_axis;
    FlightIntegrator<double> integrator(dynamics, p.CatchPoint(), p.simulation, {});
    const FlightResult r = integrator.Run(x0).result;
    double min_projection = 1e9;
    for (const FlightSample& s : r.samples) {
      min_projection = std::min(min_projection, OmegaBody(s.state).dot(axis));
    }
    return min_projection;
  };
  // Energy and |H| are conserved (to 1e-11 per step here). On the orbit that leaves the
  // intermediate axis the rate about it swings from +10 to -10 rad/s less O(perturbation^2 / 10):
  // a reversal reaches about -10, no reversal stays above 0, so -9 separates them. About a
  // stable axis the same invariants hold the rate about it within O(1e-3^2 / 10) = 1e-7 of 10:
  // 9.99 is a floor far below that and far above anything a tumble would leave.
  EXPECT_LT(rate_about(intermediate, minor), -9.0) << "the intermediate-axis spin must reverse";
  EXPECT_GT(rate_about(major, minor), 9.99);
  EXPECT_GT(rate_about(minor, major), 9.99);
}

// Vacuum with gravity: G follows the parabola exactly. dopri5 integrates polynomials of degree
// <= 5 without truncation error and its dense output is exact for quadratics, so the trajectory
// and the located ground contact agree with the closed forms to rounding.
TEST(BoomerangDynamics, GravityOnlyFollowsTheParabolaAndLandsOnTime) {
  Problem p = PaperStandardProblem();
  p.environment.air_density = 0.0;
  p.throw_parameters.release_height = 1.7;
  p.throw_parameters.speed = 18.0;
  p.throw_parameters.elevation = DegreesToRadians(35.0);
  p.throw_parameters.azimuth = DegreesToRadians(30.0);
  for (IntegratorType type : {IntegratorType::kDormandPrince5, IntegratorType::kRk4}) {
    p.simulation.integrator = type;
    const FlightResult r = Simulate(p);
    ASSERT_EQ(r.end_reason, FlightEndReason::kLanded);
    const double g = p.environment.gravity;
    const Eigen::Vector3d v0 = VelocityInertial(InitialState(p.throw_parameters));
    const double h0 = p.throw_parameters.release_height;
    const double t_land = (v0(2) + std::sqrt(v0(2) * v0(2) + 2 * g * h0)) / g;
    // Rounding alone, counted: at most ~2250 steps (RK4's 1 ms over the 2.25 s flight), each
    // rounding positions of up to 33 m and velocities of up to 18 m/s by about u, add at most
    // ~1e-11 m to the position linearly (the landing point's 1e-10 and the samples' keep a factor
    // ten), ~6e-12 m to Z, hence 5e-13 s to the landing time at V_Z = -12 m/s and ~3e-12 m to the
    // apex height (where dZ/dt = 0, so the located time's error enters only to second order).
    EXPECT_NEAR(r.flight_time, t_land, 1e-11);
    ASSERT_TRUE(r.landing_point.has_value());
    EXPECT_NEAR((*r.landing_point - Eigen::Vector3d(v0(0) * t_land, v0(1) * t_land, 0)).norm(), 0.0,
                1e-10);
    EXPECT_NEAR(r.max_height, h0 + v0(2) * v0(2) / (2 * g), 1e-11);
    for (const FlightSample& s : r.samples) {
      const double t = s.time;
      const Eigen::Vector3d expected(v0(0) * t, v0(1) * t, h0 + v0(2) * t - 0.5 * g * t * t);
      // The same ~1e-11 m of rounding as the landing point's (counted above): a factor ten.
      EXPECT_NEAR((PositionInertial(s.state) - expected).norm(), 0.0, 1e-10) << t;
    }
  }
}

// A vertical throw in vacuum with C at the release point: the distance to C peaks at the apex
// and the first closest approach afterwards is the pass through C at t = 2 v / g, miss 0.
TEST(BoomerangDynamics, VerticalThrowReturnsThroughTheCatchPoint) {
  Problem p = PaperStandardProblem();
  p.environment.air_density = 0.0;
  p.throw_parameters.speed = 12.0;
  p.throw_parameters.elevation = DegreesToRadians(90.0);
  p.throw_parameters.attitude_zxz.reset();
  // A small horizontal drift: the closest approach then lies just after t = 2 v_z / g, at the
  // root of d/dt |P - C|^2 = 0 of the analytic parabola, found here by Newton iteration.
  const double vx = 0.5;
  p.throw_parameters.elevation = std::atan2(12.0, vx);
  p.throw_parameters.speed = std::hypot(12.0, vx);
  const FlightResult r = Simulate(p);
  ASSERT_EQ(r.return_point.kind, ReturnKind::kClosestApproach);
  const double g = p.environment.gravity, vz = 12.0;
  auto rate = [&](double t) {  // (P - C)·V for P - C = (vx t, 0, vz t - g t^2/2)
    return vx * t * vx + (vz * t - 0.5 * g * t * t) * (vz - g * t);
  };
  double t = 2 * vz / g;
  for (int k = 0; k < 50; ++k) {
    const double dt = 1e-6;
    t -= rate(t) / ((rate(t + dt) - rate(t - dt)) / (2 * dt));
  }
  // The parabola to rounding, as above: ~1e-11 m in P over the steps, so ~1e-11 m x 12 m/s over
  // |V|^2 = 144 m^2/s^2, ~1e-12 s, in the root of (P - C)·V, located to EventTimeWidth
  // (flight_events.h, below 3e-15 s); the miss ~1e-11 m. 1e-9 keeps a wide margin on both.
  EXPECT_NEAR(r.return_point.time, t, 1e-9);
  const Eigen::Vector3d miss(vx * t, 0.0, vz * t - 0.5 * g * t * t);
  EXPECT_NEAR((r.return_point.miss_vector - miss).norm(), 0.0, 1e-9);
  EXPECT_TRUE(r.reached_outbound_peak);
  EXPECT_EQ(r.end_reason, FlightEndReason::kLanded);
}

}  // namespace
}  // namespace boomerang
