// A forward-mode number with two derivative lanes, for the blade elements' section loads as
// functions of a station's two in-plane airspeed components (u_c, u_n): the partial derivatives
// from which the loads' Jacobian follows by the chain rule (blade_element_aerodynamics.h). Unlike
// ceres::Jet<double, 2>, whose lanes sit in an Eigen packet, its members are plain doubles, so
// that a loop over stations of it vectorises across the stations. Only the operations the
// section code needs are defined; mixed operations with double carry no derivative work.
#ifndef BOOMERANG_AERO_DUAL2_H_
#define BOOMERANG_AERO_DUAL2_H_

#include <cmath>

#include "boomerang/core/scalar.h"

namespace boomerang {

struct Dual2 {
  double a = 0.0;   // the value
  double d0 = 0.0;  // its derivative along the first lane
  double d1 = 0.0;  // and the second

  Dual2() = default;
  // A constant (implicit, as ceres::Jet's, so that T(x) and mixed expressions read alike).
  Dual2(double value) : a(value) {}  // NOLINT(google-explicit-constructor)
  Dual2(double value, double derivative0, double derivative1)
      : a(value), d0(derivative0), d1(derivative1) {}
};

template <>
struct ScalarTraits<Dual2> {
  static double Value(const Dual2& x) { return x.a; }
};

inline Dual2 operator-(const Dual2& x) { return {-x.a, -x.d0, -x.d1}; }
inline Dual2 operator+(const Dual2& x, const Dual2& y) {
  return {x.a + y.a, x.d0 + y.d0, x.d1 + y.d1};
}
inline Dual2 operator-(const Dual2& x, const Dual2& y) {
  return {x.a - y.a, x.d0 - y.d0, x.d1 - y.d1};
}
inline Dual2 operator*(const Dual2& x, const Dual2& y) {
  return {x.a * y.a, x.d0 * y.a + x.a * y.d0, x.d1 * y.a + x.a * y.d1};
}
inline Dual2 operator/(const Dual2& x, const Dual2& y) {
  const double inverse = 1.0 / y.a;
  const double q = x.a * inverse;
  return {q, (x.d0 - q * y.d0) * inverse, (x.d1 - q * y.d1) * inverse};
}
inline Dual2 operator+(const Dual2& x, double y) { return {x.a + y, x.d0, x.d1}; }
inline Dual2 operator+(double x, const Dual2& y) { return {x + y.a, y.d0, y.d1}; }
inline Dual2 operator-(const Dual2& x, double y) { return {x.a - y, x.d0, x.d1}; }
inline Dual2 operator-(double x, const Dual2& y) { return {x - y.a, -y.d0, -y.d1}; }
inline Dual2 operator*(const Dual2& x, double y) { return {x.a * y, x.d0 * y, x.d1 * y}; }
inline Dual2 operator*(double x, const Dual2& y) { return {x * y.a, x * y.d0, x * y.d1}; }
inline Dual2 operator/(double x, const Dual2& y) {
  const double inverse = 1.0 / y.a;
  const double q = x * inverse;
  return {q, -q * y.d0 * inverse, -q * y.d1 * inverse};
}
inline Dual2& operator+=(Dual2& x, const Dual2& y) { return x = x + y; }
inline Dual2& operator-=(Dual2& x, const Dual2& y) { return x = x - y; }
inline Dual2& operator*=(Dual2& x, const Dual2& y) { return x = x * y; }

// sqrt(x) for x > 0 (the derivative is infinite at 0; the blade elements never ask there).
inline Dual2 sqrt(const Dual2& x) {
  const double root = std::sqrt(x.a);
  const double half_inverse = 0.5 / root;
  return {root, x.d0 * half_inverse, x.d1 * half_inverse};
}

}  // namespace boomerang

#endif  // BOOMERANG_AERO_DUAL2_H_
