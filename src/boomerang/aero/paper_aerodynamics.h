// The paper's aerodynamics (model.md §4): lift on the outer span of each arm with constant (or
// Hess) lift coefficient, drag element by element, lift torques about G. Closed forms in
// polynomial form, finite as the spin rate goes to zero.
#ifndef BOOMERANG_AERO_PAPER_AERODYNAMICS_H_
#define BOOMERANG_AERO_PAPER_AERODYNAMICS_H_

#include <cmath>

#include "boomerang/aero/aerodynamic_loads.h"
#include "boomerang/body/two_wing_geometry.h"
#include "boomerang/core/scalar.h"
#include "boomerang/model/attitude.h"
#include "boomerang/model/problem.h"

namespace boomerang {

// ∫_0^L (a + s x) |a + s x| dx in closed form. Where a + s x changes sign inside (0, L) the
// integral is split at the root, so the result is exact and continuous (u|u| is C^1), and no
// division by s occurs when s -> 0: each piece is a polynomial ∫ ±(a + s x)^2 dx.
template <typename T>
T SignedSquareIntegral(const T& a, const T& s, double length) {
  // [a^2 x + a s x^2 + s^2 x^3 / 3] from 0 to x.
  const auto square_integral_from_0 = [&a, &s](const T& x) {
    return x * (a * a + x * (a * s + x * (s * s) * (1.0 / 3.0)));
  };
  const double u0 = ScalarPart(a);
  const double u1 = ScalarPart(a) + ScalarPart(s) * length;
  if (u0 >= 0.0 && u1 >= 0.0) return square_integral_from_0(T(length));
  if (u0 <= 0.0 && u1 <= 0.0) return -square_integral_from_0(T(length));
  const T root = -a / s;  // inside (0, L): s cannot be 0 when the signs differ.
  const T first = square_integral_from_0(root);
  const T whole = square_integral_from_0(T(length));
  // u0 > 0: +∫_0^root - ∫_root^L = 2 first - whole; u0 < 0: the opposite.
  return u0 > 0.0 ? T(2) * first - whole : whole - T(2) * first;
}

class PaperAerodynamics {
 public:
  PaperAerodynamics(const TwoWingGeometry& geometry, const AerodynamicsConfig& config,
                    double air_density)
      : lifting_span_(geometry.lifting_span()),
        lift_line_offset_(geometry.lift_line_offset()),
        lift_factor_(0.5 * air_density * geometry.shape().arm_width),
        drag_factor_(0.5 * air_density * config.drag_coefficient * geometry.shape().thickness),
        lift_coefficient_(config.lift_coefficient),
        hess_lift_curve_(config.lift_curve == LiftCurve::kHess) {}

  // v_air_body: velocity of G relative to the air, body frame [m/s]; omega_body [rad/s];
  // scales: C_L's and C_D's multipliers, in P (double, or T itself when they are free).
  template <typename T, typename P = double>
  AerodynamicLoads<T> Loads(const Vector3<T>& v_air_body, const Vector3<T>& omega_body,
                            const SectionScales<P>& scales = {}) const {
    const T& vx = v_air_body(0);
    const T& vy = v_air_body(1);
    const T& w3 = omega_body(2);
    const double lb = lifting_span_;
    const double lb2 = lb * lb, lb3 = lb2 * lb, lb4 = lb3 * lb;

    // C_a = 1/2 rho C_L l (times a scale of 1 it rounds as without).
    const T c_lift = T(lift_factor_) * LiftCoefficient(v_air_body) * scales.lift;
    // [18]: ∫_0^Lb (x w3 + vy)^2 dx and ∫_0^Lb (vx - y w3)^2 dy.
    const T lift1 = c_lift * (vy * vy * lb + vy * w3 * lb2 + w3 * w3 * (lb3 / 3.0));
    const T lift2 = c_lift * (vx * vx * lb - vx * w3 * lb2 + w3 * w3 * (lb3 / 3.0));
    // [19, 20]: first moments of the same integrands, plus the lift lines' offsets from G.
    const T d(lift_line_offset_);
    const T torque_x =
        c_lift * (vx * vx * (lb2 / 2.0) - vx * w3 * (2.0 * lb3 / 3.0) + w3 * w3 * (lb4 / 4.0)) -
        lift1 * d;
    const T torque_y =
        -c_lift * (vy * vy * (lb2 / 2.0) + vy * w3 * (2.0 * lb3 / 3.0) + w3 * w3 * (lb4 / 4.0)) +
        lift2 * d;
    // Drag against each element's chordwise motion: u1 = vy + w3 x on arm 1 (chord along y),
    // u2 = vx - w3 y on arm 2 (chord along x).
    const T drag_factor = T(drag_factor_) * scales.drag;
    const T drag1 = -drag_factor * SignedSquareIntegral<T>(vy, w3, lb);
    const T drag2 = -drag_factor * SignedSquareIntegral<T>(vx, -w3, lb);

    AerodynamicLoads<T> loads;
    loads.force_body << drag2, drag1, lift1 + lift2;
    loads.torque_body << torque_x, torque_y, T(0);
    return loads;
  }

  // C_L: constant, or Hess' C_L0 + 2 pi sin(alpha) with sin(alpha) = -V_z / |V| (model.md [15]).
  template <typename T>
  T LiftCoefficient(const Vector3<T>& v_air_body) const {
    if (!hess_lift_curve_) return T(lift_coefficient_);
    using std::sqrt;
    const T speed_squared = v_air_body.squaredNorm();
    // With G at rest relative to the air alpha is undefined (the spinning arms still lift);
    // C_L0 keeps the value and its derivatives finite there, and the jump is confined to
    // airspeeds below 1e-12 m/s. Like the paper's [15], this lift curve has no stall.
    if (ScalarPart(speed_squared) < 1e-24) return T(lift_coefficient_);
    return T(lift_coefficient_) - T(2.0 * 3.141592653589793) * v_air_body(2) / sqrt(speed_squared);
  }

 private:
  double lifting_span_;      // L_b [m]
  double lift_line_offset_;  // b + l/2 [m]
  double lift_factor_;       // 1/2 rho l [kg/m^2]; times C_L gives C_a
  double drag_factor_;       // C_d = 1/2 rho C_D e [kg/m^2]
  double lift_coefficient_;
  bool hess_lift_curve_;
};

}  // namespace boomerang

#endif  // BOOMERANG_AERO_PAPER_AERODYNAMICS_H_
