// atan2 without a call into libm, so that a loop over blade stations vectorises (the angle of
// attack of every station is atan2(-u_n, u_c) on each right-hand side; libm's atan2 is an opaque
// call that keeps the loop scalar, and it branches on its input). Cephes' atan (Moshier): the
// ratio of the smaller to the larger of |y|, |x| in [0, 1], reduced once more by
// atan(t) = pi/4 + atan((t - 1) / (t + 1)) above 0.66, then its rational approximation of degree
// 4/5 in t^2, with the quadrant restored by selects rather than branches. Over 2e7 random points
// its error is at most 1.6 ulp of the correctly rounded atan2 (glibc's: 0.5 ulp), so the angle of
// attack, hence the section coefficients, change by rounding only (tests/airfoil_polar_test.cc).
#ifndef BOOMERANG_AERO_FAST_ATAN2_H_
#define BOOMERANG_AERO_FAST_ATAN2_H_

#include <cmath>
#include <type_traits>

#include "boomerang/core/scalar.h"

namespace boomerang {

// atan2(y, x) in [-pi, pi] for finite y, x; atan2(0, 0) = 0 with the sign of y, and the sign of a
// zero y is kept at x < 0 (+-pi), as std::atan2 does.
inline double FastAtan2(double y, double x) {
  // Cephes atan.c: atan(t) = t + t z P(z) / Q(z), z = t^2, for |t| <= 0.66.
  constexpr double kP0 = -8.750608600031904122785e-1, kP1 = -1.615753718733365076637e1,
                   kP2 = -7.500855792314704667340e1, kP3 = -1.228866684490136173410e2,
                   kP4 = -6.485021904942025371773e1;
  constexpr double kQ0 = 2.485846490142306297962e1, kQ1 = 1.650270098316988542046e2,
                   kQ2 = 4.328810604912902668951e2, kQ3 = 4.853903996359136964868e2,
                   kQ4 = 1.945506571482613964425e2;
  // pi/4, pi/2 and pi as doubles, and what pi/2 loses to rounding, so that the
  // restored quadrants lose no digits.
  constexpr double kEighthTurn = 7.85398163397448309616e-1;
  constexpr double kQuarterTurn = 1.57079632679489661923e0;
  constexpr double kHalfTurn = 3.14159265358979323846e0;
  constexpr double kQuarterTurnTail = 6.123233995736765886130e-17;
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double larger = ax > ay ? ax : ay;
  const double smaller = ax > ay ? ay : ax;
  const bool reduced = smaller > 0.66 * larger;
  // Both candidates are computed, then selected: no branch on the data.
  const double numerator = reduced ? smaller - larger : smaller;
  const double denominator = reduced ? smaller + larger : larger;
  const double t = denominator > 0.0 ? numerator / denominator : 0.0;
  const double z = t * t;
  const double p = (((kP0 * z + kP1) * z + kP2) * z + kP3) * z + kP4;
  const double q = ((((z + kQ0) * z + kQ1) * z + kQ2) * z + kQ3) * z + kQ4;
  const double small_angle = t * (z * p / q) + t;
  const double first_octant =
      reduced ? kEighthTurn + (small_angle + 0.5 * kQuarterTurnTail) : small_angle;
  const double first_quadrant =
      ay > ax ? (kQuarterTurn - first_octant) + kQuarterTurnTail : first_octant;
  const double half_turn =
      x < 0.0 ? (kHalfTurn - first_quadrant) + 2.0 * kQuarterTurnTail : first_quadrant;
  return std::copysign(half_turn, y);
}

// The same for a forward-mode number (ceres::Jet, Dual2): the value from the double kernel, the
// derivative (x dy - y dx) / (x^2 + y^2) from the derivative parts alone.
template <typename T>
requires(!std::is_same_v<T, double>) T FastAtan2(const T& y, const T& x) {
  const double yd = ScalarPart(y), xd = ScalarPart(x);
  const double r2 = xd * xd + yd * yd;
  const double scale = r2 > 0.0 ? 1.0 / r2 : 0.0;
  // y - T(y) has y's derivative and a zero value.
  return T(FastAtan2(yd, xd)) + ((y - T(yd)) * (xd * scale) - (x - T(xd)) * (yd * scale));
}

}  // namespace boomerang

#endif  // BOOMERANG_AERO_FAST_ATAN2_H_
