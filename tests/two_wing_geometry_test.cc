// Mass properties of the paper's boomerang against the check figures of model.md §3 and against
// an independent midpoint quadrature of the same integrals.
#include "boomerang/body/two_wing_geometry.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "boomerang/flight/boomerang_dynamics.h"

namespace boomerang {
namespace {

BoomerangShape PaperShape() {
  BoomerangShape s;
  s.arm_length = 0.40;
  s.arm_width = 0.05;
  s.thickness = 0.004;
  s.areal_density = 2.56;
  return s;
}

// The figures are printed to 7 significant digits, so they hold to half a unit in the last one.
TEST(TwoWingGeometry, MatchesTheCheckFiguresOfModelSection3) {
  const TwoWingGeometry g(PaperShape());
  // The mass is exact in decimals, 2.56 * (2 * 0.40 * 0.05 + 0.05^2) = 0.1088: the literals'
  // and four operations' roundings of values below 0.11 (ulp 1.4e-17), far within 1e-15.
  EXPECT_NEAR(g.mass(), 0.1088, 0.5e-16 + 1e-15);
  EXPECT_NEAR(g.cg_offset(), 0.080882, 0.5e-6);
  const Eigen::Matrix3d& i = g.inertia_body();
  // model.md §3's figures, printed to 7 digits: half a unit of the last digit (the exact values
  // are 2.0669020e-3, 1.2197647e-3 and 4.1338039e-3; the computed ones a few ulp from them).
  EXPECT_NEAR(i(0, 0), 2.066902e-3, 0.5e-9);
  EXPECT_NEAR(i(1, 1), 2.066902e-3, 0.5e-9);
  EXPECT_NEAR(i(0, 1), 1.219765e-3, 0.5e-9);
  EXPECT_NEAR(i(1, 0), 1.219765e-3, 0.5e-9);
  EXPECT_NEAR(i(2, 2), 4.133804e-3, 0.5e-9);

  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(i);
  const Eigen::Vector3d moments = eigen.eigenvalues();  // ascending
  EXPECT_NEAR(moments(0), 0.8471e-3, 0.5e-7);
  EXPECT_NEAR(moments(1), 3.2867e-3, 0.5e-7);
  EXPECT_NEAR(moments(2), 4.1338e-3, 0.5e-7);
  // The axes are (1, -1, 0)/sqrt(2) and (1, 1, 0)/sqrt(2) exactly; the solver's are a few u |I|
  // over the gap 0.85e-3 off, ~1e-15 rad, which moves |dot| only to second order: its error is
  // the two norms' few u, which 1e-12 bounds.
  const Eigen::Vector3d axis_min = eigen.eigenvectors().col(0);
  EXPECT_NEAR(std::abs(axis_min.dot(Eigen::Vector3d(1, -1, 0).normalized())), 1.0, 1e-12);
  const Eigen::Vector3d axis_mid = eigen.eigenvectors().col(1);
  EXPECT_NEAR(std::abs(axis_mid.dot(Eigen::Vector3d(1, 1, 0).normalized())), 1.0, 1e-12);
}

TEST(TwoWingGeometry, FlatPlateIdentitiesHoldForAnyValidShape) {
  for (double arm : {0.1, 0.3, 0.55, 1.2}) {
    for (double chord_fraction : {0.05, 0.2, 0.5}) {
      BoomerangShape s = PaperShape();
      s.arm_length = arm;
      s.arm_width = chord_fraction * arm;
      s.thickness = 0.1 * s.arm_width;
      const TwoWingGeometry g(s);
      const Eigen::Matrix3d& i = g.inertia_body();
      const double scale = i(2, 2);
      // I_zz adds I_xx + I_yy within each rectangle, then the rectangles; I_xx + I_yy adds the
      // rectangles first: four positive terms in two orders, ~2 u each way (1e-15 = 4.5 eps).
      // I_xx and I_yy come from different cube differences of the two rectangles (mirror images
      // only as a whole), each a few roundings amplified at most a few times by the cancellation in
      // b_max^3 - b_min^3: well within 1e-14. inverse * I is I to cond(I) ~ 5 (these L shapes'
      // principal moments) times a few eps per entry: ~3e-14 over the nine, within 1e-12.
      EXPECT_NEAR(i(2, 2), i(0, 0) + i(1, 1), 1e-15 * scale);
      EXPECT_EQ(i(0, 2), 0.0);
      EXPECT_EQ(i(1, 2), 0.0);
      EXPECT_NEAR(i(0, 0), i(1, 1), 1e-14 * scale);  // symmetric about the diagonal x = y
      EXPECT_GT(i(0, 1), 0.0);                       // mass lies where x y < 0
      EXPECT_NEAR((g.inverse_inertia_body() * i - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    }
  }
}

// A midpoint rule on an n x n grid per rectangle is exact for linear integrands and has error
// (h^2 / 24) ∬ f'' for quadratics: with n = 400 the relative error is below 1e-5.
TEST(TwoWingGeometry, AgreesWithAnIndependentQuadrature) {
  const TwoWingGeometry g(PaperShape());
  const double sigma = PaperShape().areal_density;
  double mass = 0.0, first_x = 0.0, first_y = 0.0, ixx = 0.0, iyy = 0.0, ixy = 0.0;
  for (const PlanformRectangle& r : {g.arm1(), g.arm2()}) {
    const int n = 400;
    const double hx = (r.x_max - r.x_min) / n, hy = (r.y_max - r.y_min) / n;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const double x = r.x_min + (a + 0.5) * hx, y = r.y_min + (b + 0.5) * hy;
        const double dm = sigma * hx * hy;
        mass += dm;
        first_x += dm * x;
        first_y += dm * y;
        ixx += dm * y * y;
        iyy += dm * x * x;
        ixy -= dm * x * y;
      }
    }
  }
  // Exact for the mass but for rounding: 2 x 400^2 additions of dm, each rounding by at most an
  // ulp of the running sum (< mass), so at most that many ulp of the mass in all.
  EXPECT_NEAR(mass, g.mass(), 2.0 * 400.0 * 400.0 * std::numeric_limits<double>::epsilon() * mass);
  // G is the centre of gravity: first moments vanish (midpoint rule is exact for them).
  EXPECT_NEAR(first_x, 0.0, 1e-14);
  EXPECT_NEAR(first_y, 0.0, 1e-14);
  EXPECT_NEAR(ixx, g.inertia_body()(0, 0), 1e-5 * ixx);
  EXPECT_NEAR(iyy, g.inertia_body()(1, 1), 1e-5 * iyy);
  EXPECT_NEAR(ixy, g.inertia_body()(0, 1), 1e-5 * std::abs(ixy));
}

TEST(TwoWingGeometry, RejectsShapesThatAreNotBoomerangs) {
  std::string error;
  BoomerangShape s = PaperShape();
  s.arm_width = s.arm_length;
  EXPECT_FALSE(TwoWingGeometry::IsValid(s, &error));
  EXPECT_NE(error.find("arm_width"), std::string::npos);
  // The thickness is the paper model's drag reference, not geometry: the shape stays valid, and
  // only the paper model needs it below the chord.
  s = PaperShape();
  s.thickness = s.arm_width;
  EXPECT_TRUE(TwoWingGeometry::IsValid(s, &error));
  AerodynamicsConfig aero;
  EXPECT_FALSE(BoomerangDynamics::IsValid(s, aero, &error));
  EXPECT_NE(error.find("thickness"), std::string::npos);
  aero.model = AerodynamicModel::kBladeElement;
  EXPECT_TRUE(BoomerangDynamics::IsValid(s, aero, &error)) << error;
  s = PaperShape();
  s.areal_density = std::nan("");
  EXPECT_FALSE(TwoWingGeometry::IsValid(s, &error));
  EXPECT_THROW(TwoWingGeometry{s}, std::invalid_argument);
  EXPECT_TRUE(TwoWingGeometry::IsValid(PaperShape(), &error));
}

}  // namespace
}  // namespace boomerang
