// Quaternion, R_bi and ZXZ angles: round trips over many random attitudes, [7] against [8],
// and the kinematics [4, 5] against dR_bi/dt = -[w×] R_bi.
#include "boomerang/model/attitude.h"

#include <gtest/gtest.h>

#include <random>

#include "boomerang/core/units.h"

namespace boomerang {
namespace {

constexpr int kAttitudes = 2000;

Quaternion4<double> RandomUnitQuaternion(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Quaternion4<double> q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q / q.norm();
}

TEST(Attitude, RotationFromQuaternionIsProperOrthogonal) {
  std::mt19937_64 rng(1);
  for (int n = 0; n < kAttitudes; ++n) {
    const Matrix3<double> r = RotationBodyFromInertial<double>(RandomUnitQuaternion(rng));
    // |Q|^2 = 1 to about 3 eps after the division by the norm, and [7] is |Q|^2 times a
    // rotation: R R^T = |Q|^4 I and det R = |Q|^6 are 1 to ~6 and ~9 eps. R's entries carry
    // 1.5-4.5 eps more (3 to 9 roundings of unit-sized terms), R R^T's entries ~12 eps at worst
    // (twice a row's error plus three roundings), ~35 eps over the nine; the determinant ~15 eps
    // from the entries and ~5 of its own: 1e-14 = 45 eps bounds both worst cases.
    EXPECT_NEAR((r * r.transpose() - Matrix3<double>::Identity()).norm(), 0.0, 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  }
}

TEST(Attitude, QuaternionMatrixQuaternionRoundTripToMachinePrecision) {
  std::mt19937_64 rng(2);
  for (int n = 0; n < kAttitudes; ++n) {
    Quaternion4<double> q = RandomUnitQuaternion(rng);
    if (q(3) < 0) q = -q;
    const Quaternion4<double> back = QuaternionFromRotation<double>(RotationBodyFromInertial(q));
    EXPECT_GE(back(3), 0.0);
    // Shepperd's largest candidate is at least 1 under the square root and its divisor at least
    // 2, so R's entries, each ~5 eps off, give components ~10 eps off: 4 of them, well within
    // 1e-14 = 45 eps.
    EXPECT_NEAR((back - q).norm(), 0.0, 1e-14) << q.transpose();
  }
}

// The sign convention: Q = (0, 0, sin 45°, cos 45°) is the body frame turned +90° about Z, so its
// x axis is inertial Y and v_b = R_bi v_i maps inertial Y to (1, 0, 0), inertial X to (0, -1, 0).
TEST(Attitude, HughesConventionMapsInertialToBody) {
  const double a = DegreesToRadians(90.0);
  const Quaternion4<double> about_z(0.0, 0.0, std::sin(a / 2), std::cos(a / 2));
  const Matrix3<double> r = RotationBodyFromInertial<double>(about_z);
  const Vector3<double> y_in_body = r * Vector3<double>(0, 1, 0);
  // sin and cos of pi/4 to half an ulp, and two or three roundings per entry of R: a few eps of
  // unit-sized entries, within 1e-15 = 4.5 eps.
  EXPECT_NEAR((y_in_body - Vector3<double>(1, 0, 0)).norm(), 0.0, 1e-15)
      << "the body x axis is inertial Y after +90 deg about Z";
  EXPECT_NEAR((r * Vector3<double>(1, 0, 0) - Vector3<double>(0, -1, 0)).norm(), 0.0, 1e-15);
}

TEST(Attitude, ZxzMatrixOfEquation8AgreesWithQuaternionMatrixOfEquation7) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi), incl(0.0, kPi);
  for (int n = 0; n < kAttitudes; ++n) {
    const Vector3<double> zxz(angle(rng), incl(rng), angle(rng));
    const Matrix3<double> r8 = RotationFromZxz<double>(zxz);
    // Build the same attitude as a product of quaternions of the three elementary rotations,
    // independently of [8]: R = R_z(theta) R_x(i) R_z(beta).
    auto elementary = [](int axis, double a) {
      Quaternion4<double> q = Quaternion4<double>::Zero();
      q(axis) = std::sin(a / 2);
      q(3) = std::cos(a / 2);
      return RotationBodyFromInertial<double>(q);
    };
    const Matrix3<double> r7 =
        elementary(2, zxz(2)) * elementary(0, zxz(1)) * elementary(2, zxz(0));
    // [8]'s entries are products of three sines and cosines (about 4 eps each); the product of
    // three elementary matrices (~2.5 eps per entry, 2 eps more per product of unit rows) about
    // 10 eps: at most ~14 eps per entry, 3 * 14 eps = 9e-15 over the nine.
    EXPECT_NEAR((r8 - r7).norm(), 0.0, 1e-14);
  }
}

TEST(Attitude, ZxzRoundTripAwayFromTheGimbalLock) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> angle(-kPi + 1e-6, kPi - 1e-6), incl(1e-3, kPi - 1e-3);
  for (int n = 0; n < kAttitudes; ++n) {
    const Vector3<double> zxz(angle(rng), incl(rng), angle(rng));
    const Matrix3<double> r = RotationFromZxz<double>(zxz);
    const Vector3<double> back = ZxzFromRotation<double>(r);
    // Away from i = 0, pi the angles are well conditioned: errors of order eps / sin(i).
    EXPECT_NEAR((back - zxz).norm(), 0.0, 1e-13 / std::sin(zxz(1))) << zxz.transpose();
    const Vector3<double> via_quaternion =
        ZxzFromRotation<double>(RotationBodyFromInertial<double>(QuaternionFromRotation(r)));
    EXPECT_NEAR((via_quaternion - zxz).norm(), 0.0, 1e-13 / std::sin(zxz(1)));
  }
}

TEST(Attitude, ZxzAtZeroInclinationKeepsTheWholeTurnInBeta) {
  const Matrix3<double> r = RotationFromZxz<double>(Vector3<double>(0.3, 0.0, 0.4));
  const Vector3<double> back = ZxzFromRotation<double>(r);
  // sin i = 0 exactly, so i = atan2(0, 1) = 0 exactly. R is [[c, s], [-s, c]] with c, s =
  // cos(0.7), sin(0.7) to ~4 u and ~3 u (u = 2^-53: two products and a sum each): atan2 gives
  // 0.7 to ~5 u (plus 0.3 + 0.4 against the literal 0.7, ~1.5 u), and R of it differs by the
  // radial part of that error and two roundings, ~8 u = 9e-16 over the four entries.
  EXPECT_NEAR(back(1), 0.0, 1e-15);
  EXPECT_NEAR(back(0) + back(2), 0.7, 1e-15);
  EXPECT_NEAR((RotationFromZxz<double>(back) - r).norm(), 0.0, 1e-15);
}

// dR_bi/dt = -[w×] R_bi along the flow dQ/dt. R(Q) is quadratic in Q (it is used as it stands,
// not divided by |Q|^2), so the central difference of R along Q +- dt dQ is its exact derivative:
// no truncation error, only rounding, a few ulp of R's O(1) entries over 2 dt = 2e-5 (about
// 2e-11 an entry, 1e-10 over nine) and a few ulp of the O(|w|) products: 1e-9 + 1e-14 |w|.
TEST(Attitude, QuaternionKinematicsMatchTheRotationMatrixKinematics) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 10.0);
  for (int n = 0; n < 200; ++n) {
    const Quaternion4<double> q = RandomUnitQuaternion(rng);
    const Vector3<double> w(normal(rng), normal(rng), normal(rng));
    const Quaternion4<double> dq = QuaternionRate<double>(q, w);
    // Q . (Omega(w) Q) / 2 is exactly 0 (Omega is antisymmetric); each component of dQ carries
    // ~3 u |w| of rounding, so the dot of four is below ~16 u |w| = 2e-15 |w|.
    EXPECT_NEAR(q.dot(dq), 0.0, 1e-14 * w.norm()) << "the rate must preserve |Q|";
    const double dt = 1e-5;
    const Matrix3<double> r_plus = RotationBodyFromInertial<double>(q + dt * dq);
    const Matrix3<double> r_minus = RotationBodyFromInertial<double>(q - dt * dq);
    const Matrix3<double> dr_numeric = (r_plus - r_minus) / (2 * dt);
    const Matrix3<double> dr_expected = -CrossMatrix<double>(w) * RotationBodyFromInertial(q);
    // The heading's rounding: ~1e-10 from R's entries over 2 dt (1e-9 keeps a factor ten) and a
    // few ulp of the O(|w|) products, ~1e-15 |w|.
    EXPECT_NEAR((dr_numeric - dr_expected).norm(), 0.0, 1e-9 + 1e-14 * w.norm());
  }
}

}  // namespace
}  // namespace boomerang
