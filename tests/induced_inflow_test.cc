// Pitt-Peters' wake as induced_inflow.h computes it, against the model as Battipede prints it:
// the damping rho A V L^-1 y with L inverted as a matrix, and the rates M^-1 (f - damping). The
// code uses a closed form of L^-1 with its divisions rearranged for speed; these tests say that
// the rearrangement is the same model in every flow, axial to edgewise, up through the disc or
// down.
#include "boomerang/aero/induced_inflow.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "boomerang/flight/boomerang_dynamics.h"
#include "boomerang/model/state.h"

namespace boomerang {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kUnitRoundoff = 1.1102230246251565e-16;  // u = 2^-53

// Battipede's eq. 8 in the order (v_0, v_fa, v_lat), and V = diag(V_T, V_m, V_m), from the
// in-plane airspeed squared, U_z and v_0, with the code's regularisation of V_T (1e-6 m^2/s^2)
// and its V_m (docs/physics.md §11.2). In long double, and with 1 - s in c = K sqrt((1 - s) /
// (1 + s)) written as (V_T^2 - lambda^2) / (V_T (V_T + |lambda|)): 1 - s itself cancels in axial
// flow, where it is about 1e-6 / (2 lambda^2), and would put the reference's c 1e-13 off, which
// in hover is the whole fore-aft damping.
using Real = long double;
struct PrintedWake {
  Eigen::Matrix<Real, 3, 3> gain;  // L
  Eigen::Matrix<Real, 3, 1> mass_flow;
};

PrintedWake PrintedPittPeters(Real u_in_squared, Real u_z, Real v0) {
  const Real lambda = u_z + v0;
  const Real v_total = std::sqrt(u_in_squared + lambda * lambda + Real(1e-6));
  const Real v_mass = (u_in_squared + lambda * lambda + std::abs(lambda) * std::abs(v0)) / v_total;
  const Real s = std::abs(lambda) / v_total;
  const Real one_minus_s = (u_in_squared + Real(1e-6)) / (v_total * (v_total + std::abs(lambda)));
  const Real c = Real(15.0) * Real(kPi) / Real(64.0) * std::sqrt(one_minus_s / (1 + s));
  PrintedWake w;
  w.gain << Real(0.5), -c, 0, c, 4 * s / (1 + s), 0, 0, 0, 4 / (1 + s);
  w.mass_flow << v_total, v_mass, v_mass;
  return w;
}

// Flows through a 0.25 m disc: (|U_in|^2, U_z, v_0, v_fa, v_lat), from hover to edgewise flight,
// with the free stream down through the disc and up through it, as a boomerang's is.
struct Flow {
  double u_in_squared, u_z, v0, v_fa, v_lat;
};
constexpr Flow kFlows[] = {
    {0.0, 0.0, 1.2, 0.0, 0.0},       // hover
    {0.0, -2.0, 1.5, 0.3, -0.2},     // axial, the stream up through the disc
    {4.0, 0.5, 1.1, 0.4, 0.1},       // slow, skewed
    {100.0, -3.0, 0.8, -0.5, 0.6},   // climbing through its own wake
    {400.0, 0.1, 0.3, 0.2, -0.1},    // edgewise, a sport boomerang's flight
    {625.0, -0.3, 0.05, 0.01, 0.02}  // edgewise, nearly no inflow
};

// Each damping component is sum_j rho A V_k (L^-1)_kj y_j. Counted to first order, the code
// rounds each term's chain at most 31 times: lambda and lambda^2, the two sums of V_T^2 and its
// square root, the product and sum of D V_T and the reciprocal, the coefficient's two products,
// V_m's products, sums and product with 1 / V_T, rho A V_m, the term's product, and the sum or
// difference of the two terms; so it is within 31 u sum_j |term_kj| of the exact value,
// u = 2^-53 (the fore-aft component's chain is the longest; the uniform one's is about 22). The
// long-double reference, with no cancellation left, adds 2^-11 of that. The bound is 32 u.
TEST(PittPeters, TheWakesDampingIsTheGainMatrixInverted) {
  const PittPetersDisc disc(0.25, 1.225);
  const Real rho_a = Real(1.225) * Real(kPi) * Real(0.25) * Real(0.25);
  for (const Flow& f : kFlows) {
    SCOPED_TRACE(testing::Message() << "|U_in|^2 " << f.u_in_squared << ", U_z " << f.u_z);
    const PrintedWake w = PrintedPittPeters(f.u_in_squared, f.u_z, f.v0);
    const Eigen::Matrix<Real, 3, 3> inverse = w.gain.inverse();
    const Eigen::Matrix<Real, 3, 1> y(f.v0, f.v_fa, f.v_lat);
    const PittPetersDamping<double> d =
        PittPetersWakeDamping<double>(disc, f.u_in_squared, f.u_z, f.v0, f.v_fa, f.v_lat);
    const double got[3] = {d.uniform, d.fore_aft, d.lateral};
    for (int k = 0; k < 3; ++k) {
      Real expected = 0, magnitude = 0;
      for (int j = 0; j < 3; ++j) {
        const Real term = rho_a * w.mass_flow(k) * inverse(k, j) * y(j);
        expected += term;
        magnitude += std::abs(term);
      }
      EXPECT_NEAR(got[k], static_cast<double>(expected),
                  32 * kUnitRoundoff * static_cast<double>(magnitude))
          << "component " << k;
    }
  }
}

// M = rho R^3 diag(8/3, 16/45, 16/45): each rate is one subtraction and one product, so it is
// M^-1 (f - damping) from the printed M: the code rounds rho R^3 (three products), 8 or 16 times
// it, the quotient 3 / ... or 45 / ..., the difference and the product, six roundings; the test
// rounds rho R^3, 8/3 or 16/45, their product, the difference and the quotient, six too. So
// within 12 u of each other.
TEST(PittPeters, TheRatesAreTheApparentMassInverted) {
  const double radius = 0.23, density = 1.2;
  const PittPetersDisc disc(radius, density);
  const double r3 = density * radius * radius * radius;
  const Eigen::Vector3d apparent_mass = r3 * Eigen::Vector3d(8.0 / 3.0, 16.0 / 45.0, 16.0 / 45.0);
  const PittPetersDamping<double> damping{0.7, -0.2, 0.05};
  const Eigen::Vector3d f(1.3, 0.4, -0.3);
  double dv0, dv_fa, dv_lat;
  PittPetersRates<double>(disc, f(0), f(1), f(2), damping, &dv0, &dv_fa, &dv_lat);
  const Eigen::Vector3d expected =
      (f - Eigen::Vector3d(damping.uniform, damping.fore_aft, damping.lateral))
          .cwiseQuotient(apparent_mass);
  const Eigen::Vector3d got(dv0, dv_fa, dv_lat);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got(i), expected(i), 12 * kUnitRoundoff * std::abs(expected(i)));
  }
  EXPECT_DOUBLE_EQ(disc.inverse_radius, 1.0 / radius);
  EXPECT_DOUBLE_EQ(disc.density_times_area, density * kPi * radius * radius);
}

// The forcing of Pitt-Peters' first-harmonic states by the right-hand side itself (issue 31):
// f = (T, Q . x' / R, Q . y' / R), Q the first moment of the thrust about G (Peters & HaQuang
// 1988: the aerodynamic roll and pitch moments drive the first harmonics), x' downwind in the
// disc and y' = z x x'. One arm with one station and a section with no pitching moment, in the
// disc's plane: its thrust T acts at the station's place r alone, so Q = T r exactly, computed
// here from r, not from the code's torque. With the states at zero the wake's damping vanishes
// and dy/dt = M^-1 f, M = rho R^3 diag(8/3, 16/45, 16/45). A thrust downwind of G raises the
// induced flow downwind (dv_fa/dt > 0), one to the lateral side the lateral gradient.
TEST(PittPeters, TheFirstHarmonicsAreForcedByTheThrustsMomentsInTheWindsAxes) {
  BoomerangShape shape;
  shape.planform = PlanformKind::kArms;
  shape.arms = {ArmSpec{}};  // from the origin along x, 0.3 m long, chord 0.05 m
  AerodynamicsConfig aerodynamics;
  aerodynamics.model = AerodynamicModel::kBladeElement;
  aerodynamics.polar.kind = PolarKind::kConstant;
  aerodynamics.stations_per_arm = 1;
  aerodynamics.tip_loss = false;
  aerodynamics.inflow = InflowModel::kDynamic;
  Environment still_air;
  still_air.gravity = 0.0;
  const BoomerangDynamics dynamics(shape, aerodynamics, still_air);
  ASSERT_EQ(dynamics.blade_elements()->stations().size(), 1u);
  const Eigen::Vector3d r = dynamics.blade_elements()->stations()[0].position_body;
  ASSERT_EQ(r.z(), 0.0);
  ASSERT_GT(std::abs(r.y()), 0.01) << "the station is off G across the arm (its load line)";
  const double radius = dynamics.disc_radius();
  const double r3 = still_air.air_density * radius * radius * radius;
  // Flows edgewise across the disc with a little downwash, spinning, none along the arm (whose
  // spanwise part the section does not feel): U_in along -y puts the station (at +y) downwind;
  // the others put it partly on the lateral side too.
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d(0.0, -15.0, -2.0), Eigen::Vector3d(10.0, -12.0, -2.0),
        Eigen::Vector3d(-9.0, 11.0, 1.0)}) {
    StateVector<double> x = StateVector<double>::Zero();
    PositionInertial(x) = Eigen::Vector3d(0.0, 0.0, 10.0);
    VelocityInertial(x) = v;  // the body's axes are the field's (the unit quaternion below)
    AttitudeQuaternion(x) = Eigen::Vector4d(0.0, 0.0, 0.0, 1.0);
    OmegaBody(x) = Eigen::Vector3d(0.0, 0.0, 30.0);
    StateVector<double> dxdt;
    dynamics(x, &dxdt);
    const double thrust = dynamics.Loads(x).force_body.z();
    ASSERT_GT(std::abs(thrust), 0.01);
    const Eigen::Vector3d downwind = Eigen::Vector3d(-v.x(), -v.y(), 0.0).normalized();
    const Eigen::Vector3d lateral = Eigen::Vector3d::UnitZ().cross(downwind);
    const Eigen::Vector3d q = thrust * r;
    const Eigen::Vector3d expected(thrust / (8.0 / 3.0 * r3),
                                   q.dot(downwind) / radius / (16.0 / 45.0 * r3),
                                   q.dot(lateral) / radius / (16.0 / 45.0 * r3));
    // The code's disc axes fade out below 0.1 m/s of in-plane airspeed (boomerang_dynamics.h):
    // 1 / sqrt(|U_in|^2 + 0.01) against 1 / |U_in|, 0.01 / (2 |U_in|^2) < 3e-5 relative here.
    const Eigen::Vector3d got = InflowStates(dxdt);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(got(i), expected(i), 3e-5 * expected.norm())
          << "state " << i << ", v " << v.transpose();
    }
  }
}

}  // namespace
}  // namespace boomerang
