// The closed forms of model.md [18]-[20] and the element-wise drag against a numerical
// quadrature of the same span integrals, including zero spin and flow reversal on the span.
#include "boomerang/aero/paper_aerodynamics.h"

#include <gtest/gtest.h>

#include <random>

namespace boomerang {
namespace {

// Composite Simpson on n intervals: exact for cubics, error (L h^4 / 180) max|f''''| otherwise.
// The drag integrand u|u| has a kink, where Simpson drops to O(h^2) on one interval: n = 20000
// keeps that below 1e-10 relative for the spans used here.
template <typename F>
double Simpson(const F& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int k = 1; k < n; ++k) sum += f(a + k * h) * (k % 2 == 1 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

struct Quadrature {
  Eigen::Vector3d force, torque;
};

// The same model written directly as span integrals (model.md §4).
Quadrature IntegrateSpan(const TwoWingGeometry& g, double rho, double c_lift, double c_drag,
                         const Eigen::Vector3d& v, double w3) {
  const double lb = g.lifting_span(), d = g.lift_line_offset();
  const double ca = 0.5 * rho * c_lift * g.shape().arm_width;
  const double cd = 0.5 * rho * c_drag * g.shape().thickness;
  const int n = 20000;
  auto u1 = [&](double x) { return x * w3 + v(1); };
  auto u2 = [&](double y) { return v(0) - y * w3; };
  const double lift1 = ca * Simpson([&](double x) { return u1(x) * u1(x); }, 0, lb, n);
  const double lift2 = ca * Simpson([&](double y) { return u2(y) * u2(y); }, 0, lb, n);
  const double mx = ca * Simpson([&](double y) { return y * u2(y) * u2(y); }, 0, lb, n);
  const double my = ca * Simpson([&](double x) { return x * u1(x) * u1(x); }, 0, lb, n);
  const double drag1 = -cd * Simpson([&](double x) { return u1(x) * std::abs(u1(x)); }, 0, lb, n);
  const double drag2 = -cd * Simpson([&](double y) { return u2(y) * std::abs(u2(y)); }, 0, lb, n);
  return {Eigen::Vector3d(drag2, drag1, lift1 + lift2),
          Eigen::Vector3d(mx - lift1 * d, -my + lift2 * d, 0.0)};
}

TEST(PaperAerodynamics, ClosedFormsEqualQuadratureOfTheSpanIntegrals) {
  const TwoWingGeometry g{BoomerangShape{}};
  AerodynamicsConfig config;
  config.lift_coefficient = 0.45;
  config.drag_coefficient = 0.12;
  const double rho = 1.2;
  const PaperAerodynamics aero(g, config, rho);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> speed(0.0, 15.0), spin(0.0, 60.0);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d v(speed(rng), speed(rng), speed(rng));
    // Every fifth case has exactly zero spin: the closed forms must stay finite and exact there.
    const double w3 = n % 5 == 0 ? 0.0 : spin(rng);
    const AerodynamicLoads<double> loads = aero.Loads<double>(v, Eigen::Vector3d(0.0, 0.0, w3));
    const Quadrature q = IntegrateSpan(g, rho, 0.45, 0.12, v, w3);
    const double scale = 1.0 + q.force.norm();
    // Simpson is exact on the lift integrands (cubics at most) and loses below 1e-10 of the drag
    // at its kink (above); its sums of 20000 terms round by at most ~n u = 2e-12 of their
    // absolute values. The torques are lift alone times lever arms below 0.4 m: 1e-9 (1 + |F|)
    // keeps a margin on both.
    EXPECT_NEAR((loads.force_body - q.force).norm(), 0.0, 1e-9 * scale)
        << v.transpose() << " " << w3;
    EXPECT_NEAR((loads.torque_body - q.torque).norm(), 0.0, 1e-9 * scale);
    EXPECT_EQ(loads.torque_body(2), 0.0) << "the paper's model has no spin torque";
  }
}

TEST(PaperAerodynamics, SignedSquareIntegralIsContinuousAcrossTheSplit) {
  // The root of a + s x crossing the span's end: the split and the unsplit forms must meet.
  const double length = 0.3, s = 50.0;
  const double a_edge = -s * length;
  const double below = SignedSquareIntegral<double>(a_edge - 1e-9, s, length);
  const double above = SignedSquareIntegral<double>(a_edge + 1e-9, s, length);
  EXPECT_NEAR(below, above, 1e-6);
  // With s = 0 the polynomial is 2 (9 + 2 (0 + 0)) = 18 exactly; at a + s x = -1 + x the halves
  // 2 (1/3) and 2/3 cancel to an ulp of 2/3 (1.1e-16).
  EXPECT_NEAR(SignedSquareIntegral<double>(3.0, 0.0, 2.0), 18.0, 1e-15);
  EXPECT_NEAR(SignedSquareIntegral<double>(-3.0, 0.0, 2.0), -18.0, 1e-15);
  // Antisymmetric flow about mid-span: the two halves cancel.
  EXPECT_NEAR(SignedSquareIntegral<double>(-1.0, 1.0, 2.0), 0.0, 1e-15);
}

TEST(PaperAerodynamics, HessLiftCurveFollowsTheAngleOfAttack) {
  const TwoWingGeometry g{BoomerangShape{}};
  AerodynamicsConfig config;
  config.lift_coefficient = 0.3;
  config.lift_curve = LiftCurve::kHess;
  const PaperAerodynamics aero(g, config, 1.225);
  // sin(alpha) = -V_z / |V|: air meeting the lower face (V_z < 0) raises C_L.
  const double alpha = 0.1;
  const Eigen::Vector3d v(20.0 * std::cos(alpha), 0.0, -20.0 * std::sin(alpha));
  // -V_z / |V| is sin(alpha) to ~4 u (the sines, cosines and the norm's square root), times 2 pi
  // and added to 0.3: below 2e-15, within 1e-14. With V_z = 0 the lift is exactly C_L0.
  EXPECT_NEAR(aero.LiftCoefficient<double>(v), 0.3 + 2 * 3.141592653589793 * std::sin(alpha),
              1e-14);
  EXPECT_NEAR(aero.LiftCoefficient<double>(Eigen::Vector3d(5.0, 3.0, 0.0)), 0.3, 1e-15);
  EXPECT_TRUE(std::isfinite(aero.LiftCoefficient<double>(Eigen::Vector3d::Zero())));
}

}  // namespace
}  // namespace boomerang
