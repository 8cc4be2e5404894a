// Pitt-Peters' wake as induced_inflow.h computes it, against the model as Battipede prints it:
// the damping rho A V L^-1 y with L inverted as a matrix, and the rates M^-1 (f - damping). The
// code uses a closed form of L^-1 with its divisions rearranged for speed; these tests say that
// the rearrangement is the same model in every flow, axial to edgewise, up through the disc or
// down.
#include "boomerang/aero/induced_inflow.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace boomerang {
namespace {

constexpr double kPi = 3.141592653589793;

// Battipede's eq. 8 in the order (v_0, v_fa, v_lat), and V = diag(V_T, V_m, V_m), from the
// in-plane airspeed squared, U_z and v_0, with the code's regularisation of V_T (1e-6 m^2/s^2).
struct PrintedWake {
  Eigen::Matrix3d gain;  // L
  Eigen::Vector3d mass_flow;
};

PrintedWake PrintedPittPeters(double u_in_squared, double u_z, double v0) {
  const double lambda = u_z + v0;
  const double v_total = std::sqrt(u_in_squared + lambda * lambda + 1e-6);
  const double v_mass =
      (u_in_squared + lambda * lambda + std::abs(lambda) * std::abs(v0)) / v_total;
  const double s = std::abs(lambda) / v_total;
  const double c = 15.0 * kPi / 64.0 * std::sqrt((1.0 - s) / (1.0 + s));
  PrintedWake w;
  w.gain << 0.5, -c, 0.0, c, 4.0 * s / (1.0 + s), 0.0, 0.0, 0.0, 4.0 / (1.0 + s);
  w.mass_flow = Eigen::Vector3d(v_total, v_mass, v_mass);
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

// The closed form and the matrix inverse are the same formulas rounded differently: L's
// condition number is below 30 over these flows (its determinant >= 0.27, entries <= 4), and
// each side takes some ten operations, so they agree to 30 * 10 * 2^-53 ~ 3e-14 of the damping's
// size; 1e-12 is that with a margin of thirty.
TEST(PittPeters, TheWakesDampingIsTheGainMatrixInverted) {
  const PittPetersDisc disc(0.25, 1.225);
  const double rho_a = 1.225 * kPi * 0.25 * 0.25;
  for (const Flow& f : kFlows) {
    SCOPED_TRACE(testing::Message() << "|U_in|^2 " << f.u_in_squared << ", U_z " << f.u_z);
    const PrintedWake w = PrintedPittPeters(f.u_in_squared, f.u_z, f.v0);
    ASSERT_LT(w.gain.inverse().norm() * w.gain.norm(), 30.0);
    const Eigen::Vector3d y(f.v0, f.v_fa, f.v_lat);
    const Eigen::Vector3d expected = rho_a * w.mass_flow.cwiseProduct(w.gain.inverse() * y);
    const PittPetersDamping<double> d =
        PittPetersWakeDamping<double>(disc, f.u_in_squared, f.u_z, f.v0, f.v_fa, f.v_lat);
    const Eigen::Vector3d got(d.uniform, d.fore_aft, d.lateral);
    EXPECT_LE((got - expected).norm(), 1e-12 * expected.norm())
        << "got " << got.transpose() << ", printed " << expected.transpose();
  }
}

// M = rho R^3 diag(8/3, 16/45, 16/45): each rate is one subtraction and one product, so it is
// within a few rounding errors (4 ulp) of M^-1 (f - damping) computed from the printed M.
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
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got(i), expected(i), 4 * 2.2e-16 * std::abs(expected(i)));
  EXPECT_DOUBLE_EQ(disc.inverse_radius, 1.0 / radius);
  EXPECT_DOUBLE_EQ(disc.density_times_area, density * kPi * radius * radius);
}

}  // namespace
}  // namespace boomerang
