// The throw parameters of model.md §7 give the initial state they promise.
#include "boomerang/model/throw_state.h"

#include <gtest/gtest.h>

#include <random>

#include "boomerang/core/units.h"

namespace boomerang {
namespace {

struct ReleaseFrame {
  Eigen::Vector3d x, y, z, velocity;
};

ReleaseFrame Release(const ThrowParameters& t) {
  const StateVector<double> s = InitialState(t);
  const Matrix3<double> r = RotationBodyFromInertial<double>(AttitudeQuaternion(s));
  return {r.row(0).transpose(), r.row(1).transpose(), r.row(2).transpose(), VelocityInertial(s)};
}

TEST(ThrowState, LayoverZeroIsAVerticalPlaneFacingLeft) {
  ThrowParameters t;
  t.azimuth = DegreesToRadians(30.0);
  t.elevation = DegreesToRadians(10.0);
  t.layover = 0.0;
  const ReleaseFrame f = Release(t);
  const Eigen::Vector3d left(-std::sin(t.azimuth), std::cos(t.azimuth), 0.0);
  // With no layover, pitch or spin phase the rows are d, h x d and h exactly as computed here
  // (cos 0 = 1, sin 0 = 0); the quaternion and back add a few eps (attitude_test.cc), within
  // 1e-15 = 4.5 eps of unit vectors. |d| = 1 to ~3 eps, times 25 m/s: below 2e-14 m/s.
  EXPECT_NEAR((f.z - left).norm(), 0.0, 1e-15);
  EXPECT_NEAR(f.velocity.norm(), t.speed, 1e-13);
  EXPECT_NEAR(f.velocity.normalized().dot(f.z), 0.0, 1e-15) << "the velocity lies in the plane";
}

TEST(ThrowState, InclinationFollowsLayoverAndElevation) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> layover(0.0, kPi / 2), elevation(-0.5, 1.0),
      azimuth(-kPi, kPi);
  for (int n = 0; n < 500; ++n) {
    ThrowParameters t;
    t.layover = layover(rng);
    t.elevation = elevation(rng);
    t.azimuth = azimuth(rng);
    const ReleaseFrame f = Release(t);
    // cos i = z · Z = sin(phi) cos(gamma)  (model.md §7). z_Z is that product to a few eps, and
    // the frame through its quaternion a few more (1e-14 = 45 eps); the velocity, 25 m/s, is
    // normal to z to those same few eps, ~5e-14 m/s against the 1e-12 allowed; x x y . z is
    // |Q|^6 (~9 eps) plus the triple product's rounding.
    EXPECT_NEAR(f.z(2), std::sin(t.layover) * std::cos(t.elevation), 1e-14);
    EXPECT_NEAR(f.velocity.dot(f.z), 0.0, 1e-12);
    EXPECT_NEAR(f.x.cross(f.y).dot(f.z), 1.0, 1e-14) << "right-handed body frame";
  }
}

TEST(ThrowState, PitchIsTheAngleOfAttackAtRelease) {
  ThrowParameters t;
  t.layover = DegreesToRadians(40.0);
  t.elevation = DegreesToRadians(5.0);
  t.pitch = DegreesToRadians(7.0);
  const StateVector<double> s = InitialState(t);
  const Matrix3<double> r = RotationBodyFromInertial<double>(AttitudeQuaternion(s));
  const Eigen::Vector3d v_body = r * VelocityInertial(s);
  // sin(alpha) = -V_z / |V| (model.md [14]): a few eps through the rotations and the quaternion,
  // asin's slope 1 / cos(7 deg) ~ 1 keeping it so (1e-14 = 45 eps).
  EXPECT_NEAR(std::asin(-v_body(2) / v_body.norm()), t.pitch, 1e-14);
}

TEST(ThrowState, SpinPhaseMinus90PutsBodyYAlongTheVelocity) {
  ThrowParameters t;
  t.elevation = DegreesToRadians(12.0);
  t.layover = DegreesToRadians(20.0);
  t.spin_phase = DegreesToRadians(-90.0);
  const ReleaseFrame f = Release(t);
  // At -90 deg x = -(z x d) to cos(-pi/2) = 6e-17, so y = z x x is d, and at 0 deg x is d: each
  // through two cross products and the quaternion, a few eps of unit vectors (1e-15 = 4.5 eps).
  EXPECT_NEAR((f.y - f.velocity.normalized()).norm(), 0.0, 1e-15);
  t.spin_phase = 0.0;
  EXPECT_NEAR((Release(t).x - f.velocity.normalized()).norm(), 0.0, 1e-15);
}

TEST(ThrowState, ZxzAttitudeIsUsedAsGiven) {
  ThrowParameters t;
  t.elevation = DegreesToRadians(20.0);
  t.attitude_zxz =
      Eigen::Vector3d(DegreesToRadians(180.0), DegreesToRadians(10.0), DegreesToRadians(90.0));
  const ReleaseFrame f = Release(t);
  // The paper's standard throw: body y along X, the plane inclined 10 deg, the velocity 19.7 deg
  // out of the plane on its upper side (model.md §5). The frame is [8]'s to a few eps (1e-15 =
  // 4.5 eps of unit vectors); acos multiplies z_Z's few eps by 1 / sin(10 deg) = 5.8 (1e-14 = 45
  // eps); 19.7 is printed to a tenth of a degree, so 0.05.
  EXPECT_NEAR((f.y - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(std::acos(f.z(2)), DegreesToRadians(10.0), 1e-14);
  const double out_of_plane = std::asin(f.velocity.normalized().dot(f.z));
  EXPECT_NEAR(RadiansToDegrees(out_of_plane), 19.7, 0.05);
  const StateVector<double> s = InitialState(t);
  EXPECT_GE(s(9), 0.0) << "eta >= 0 so that printed quaternions compare";
  // Exact: the spin rate is copied into omega_3.
  EXPECT_NEAR((OmegaBody(s) - Eigen::Vector3d(0, 0, t.spin_rate)).norm(), 0.0, 0.0);
}

TEST(ThrowState, ThrowVectorRoundTrips) {
  ThrowParameters t;
  t.release_height = 1.1;
  t.speed = 21.0;
  t.elevation = 0.1;
  t.azimuth = 0.2;
  t.layover = 0.3;
  t.spin_rate = 50.0;
  t.spin_phase = 0.4;
  t.pitch = 0.05;
  ThrowParameters back;
  SetFromThrowVector(ToThrowVector(t), &back);
  EXPECT_EQ(ToThrowVector(back), ToThrowVector(t));
  EXPECT_EQ(ThrowParameterKey(ThrowParameter::kSpinRate), "spin_rev_per_s");
}

}  // namespace
}  // namespace boomerang
