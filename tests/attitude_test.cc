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
  EXPECT_NEAR(back(1), 0.0, 1e-15);
  EXPECT_NEAR(back(0) + back(2), 0.7, 1e-15);
  EXPECT_NEAR((RotationFromZxz<double>(back) - r).norm(), 0.0, 1e-15);
}

// R(t + dt) = R(t) + dt dR/dt + O(dt^2) with dR_bi/dt = -[w×] R_bi. A central difference of the
// quaternion propagated along dQ/dt has error O(dt^2) ~ 1e-10 at dt = 1e-5.
TEST(Attitude, QuaternionKinematicsMatchTheRotationMatrixKinematics) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 10.0);
  for (int n = 0; n < 200; ++n) {
    const Quaternion4<double> q = RandomUnitQuaternion(rng);
    const Vector3<double> w(normal(rng), normal(rng), normal(rng));
    const Quaternion4<double> dq = QuaternionRate<double>(q, w);
    EXPECT_NEAR(q.dot(dq), 0.0, 1e-14 * w.norm()) << "the rate must preserve |Q|";
    const double dt = 1e-5;
    const Matrix3<double> r_plus = RotationBodyFromInertial<double>(q + dt * dq);
    const Matrix3<double> r_minus = RotationBodyFromInertial<double>(q - dt * dq);
    const Matrix3<double> dr_numeric = (r_plus - r_minus) / (2 * dt);
    const Matrix3<double> dr_expected = -CrossMatrix<double>(w) * RotationBodyFromInertial(q);
    EXPECT_NEAR((dr_numeric - dr_expected).norm(), 0.0, 1e-6 * (1 + w.squaredNorm()));
  }
}

}  // namespace
}  // namespace boomerang
