// Attitude in Hughes' convention (model.md §1): the unit quaternion Q = (epsilon, eta) with
// vector part epsilon and scalar part eta, the matrix R_bi that maps inertial components to body
// components (v_b = R_bi v_i), the ZXZ Euler angles (beta, i, theta) of the paper, and the
// quaternion kinematics. Everything is templated on the scalar so that ceres::Jet goes through.
#ifndef BOOMERANG_MODEL_ATTITUDE_H_
#define BOOMERANG_MODEL_ATTITUDE_H_

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cmath>

#include "boomerang/core/scalar.h"

namespace boomerang {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
// Stored as (epsilon_1, epsilon_2, epsilon_3, eta): vector part first, as the paper stacks it.
template <typename T>
using Quaternion4 = Eigen::Matrix<T, 4, 1>;

// [x×]: the cross-product matrix, [x×] y = x × y (model.md [6]).
template <typename T>
Matrix3<T> CrossMatrix(const Vector3<T>& x) {
  Matrix3<T> m;
  m << T(0), -x(2), x(1), x(2), T(0), -x(0), -x(1), x(0), T(0);
  return m;
}

// R_bi = (eta^2 - eps^T eps) I3 + 2 eps eps^T - 2 eta [eps×]  (model.md [7]). For a unit Q this
// is a rotation; the formula is homogeneous of degree 2, so for any Q it is |Q|^2 times the
// rotation of Q / |Q|.
template <typename T>
Matrix3<T> RotationBodyFromInertial(const Quaternion4<T>& q) {
  // [7] written out entry by entry: the right-hand side calls this every evaluation, and the
  // expanded form is a third of the cost of assembling [eps×] and the outer product.
  const T& e1 = q(0);
  const T& e2 = q(1);
  const T& e3 = q(2);
  const T& eta = q(3);
  // The factors 2 are doubles, not T: for a Jet a product with a double is half a Jet product
  // (and 2 x rounds exactly, as before).
  const T diagonal = eta * eta - (e1 * e1 + e2 * e2 + e3 * e3);
  const T e12 = 2.0 * (e1 * e2), e13 = 2.0 * (e1 * e3), e23 = 2.0 * (e2 * e3);
  const T n1 = 2.0 * (eta * e1), n2 = 2.0 * (eta * e2), n3 = 2.0 * (eta * e3);
  Matrix3<T> r;
  r << diagonal + 2.0 * (e1 * e1), e12 + n3, e13 - n2,  //
      e12 - n3, diagonal + 2.0 * (e2 * e2), e23 + n1,   //
      e13 + n2, e23 - n1, diagonal + 2.0 * (e3 * e3);
  return r;
}

// The inverse of [7], by Shepperd's method: the largest of the four candidate divisors is used,
// so no attitude loses digits. The result has eta >= 0 (Q and -Q are the same attitude).
template <typename T>
Quaternion4<T> QuaternionFromRotation(const Matrix3<T>& r) {
  using std::sqrt;
  const T trace = r(0, 0) + r(1, 1) + r(2, 2);
  // Candidates 4 eta^2, 4 eps_k^2 (times 1); pick the largest.
  const double d[4] = {ScalarPart(trace), ScalarPart(r(0, 0)), ScalarPart(r(1, 1)),
                       ScalarPart(r(2, 2))};
  int k = 0;
  for (int j = 1; j < 4; ++j) {
    if (d[j] > d[k]) k = j;
  }
  Quaternion4<T> q;
  if (k == 0) {
    const T eta = sqrt(T(1) + trace) / T(2);
    const T f = T(1) / (T(4) * eta);
    q << (r(1, 2) - r(2, 1)) * f, (r(2, 0) - r(0, 2)) * f, (r(0, 1) - r(1, 0)) * f, eta;
  } else if (k == 1) {
    const T e1 = sqrt(T(1) + T(2) * r(0, 0) - trace) / T(2);
    const T f = T(1) / (T(4) * e1);
    q << e1, (r(0, 1) + r(1, 0)) * f, (r(0, 2) + r(2, 0)) * f, (r(1, 2) - r(2, 1)) * f;
  } else if (k == 2) {
    const T e2 = sqrt(T(1) + T(2) * r(1, 1) - trace) / T(2);
    const T f = T(1) / (T(4) * e2);
    q << (r(0, 1) + r(1, 0)) * f, e2, (r(1, 2) + r(2, 1)) * f, (r(2, 0) - r(0, 2)) * f;
  } else {
    const T e3 = sqrt(T(1) + T(2) * r(2, 2) - trace) / T(2);
    const T f = T(1) / (T(4) * e3);
    q << (r(0, 2) + r(2, 0)) * f, (r(1, 2) + r(2, 1)) * f, e3, (r(0, 1) - r(1, 0)) * f;
  }
  if (ScalarPart(q(3)) < 0.0) q = -q;
  return q;
}

// R_bi from the ZXZ angles (beta, i, theta)  (model.md [8]).
template <typename T>
Matrix3<T> RotationFromZxz(const Vector3<T>& zxz) {
  using std::cos;
  using std::sin;
  const T cb = cos(zxz(0)), sb = sin(zxz(0));
  const T ci = cos(zxz(1)), si = sin(zxz(1));
  const T ct = cos(zxz(2)), st = sin(zxz(2));
  Matrix3<T> r;
  r << ct * cb - st * ci * sb, ct * sb + st * ci * cb, st * si,   //
      -st * cb - ct * ci * sb, -st * sb + ct * ci * cb, ct * si,  //
      si * sb, -si * cb, ci;
  return r;
}

// ZXZ angles (beta, i, theta) from R_bi (model.md [9]), with i in [0, pi]. The inclination uses
// atan2 rather than acos, which loses half its digits near i = 0 and pi. At i = 0 or pi only
// beta ± theta is defined; theta is then set to 0 and beta carries the whole angle.
template <typename T>
Vector3<T> ZxzFromRotation(const Matrix3<T>& r) {
  using std::atan2;
  using std::sqrt;
  const T s = sqrt(r(0, 2) * r(0, 2) + r(1, 2) * r(1, 2));  // sin i >= 0
  Vector3<T> zxz;
  zxz(1) = atan2(s, r(2, 2));
  if (ScalarPart(s) > 1e-12) {
    zxz(0) = atan2(r(2, 0), -r(2, 1));
    zxz(2) = atan2(r(0, 2), r(1, 2));
  } else {
    // i = 0: r11 = cos(beta + theta), r12 = sin(beta + theta); i = pi: r12 = sin(beta - theta).
    zxz(0) = atan2(r(0, 1), r(0, 0));
    zxz(2) = T(0);
  }
  return zxz;
}

// dQ/dt = 1/2 Omega Q with Omega = [[-[w×], w], [-w^T, 0]]  (model.md [4, 5]), w the body rate.
template <typename T>
Quaternion4<T> QuaternionRate(const Quaternion4<T>& q, const Vector3<T>& omega_body) {
  const Vector3<T> e = q.template head<3>();
  const T& eta = q(3);
  Quaternion4<T> dq;
  dq.template head<3>() = 0.5 * (eta * omega_body - omega_body.cross(e));
  dq(3) = -0.5 * omega_body.dot(e);
  return dq;
}

}  // namespace boomerang

#endif  // BOOMERANG_MODEL_ATTITUDE_H_
