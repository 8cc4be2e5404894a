// The shipped sport boomerangs fly as measured ones do (Pomeroy & Uhlig, "Boomerang Flight
// Tests", AIAA 2014-3127): thrown by their files' [throw] (the optimizer's answer within the
// throwers' rules), the two-blade V's come back, and on the way their speed, their spin and their
// bank (the disc's angle to the horizontal) all fall. The two-blade V goes out the 20-40 m of a
// sport throw. The small tri-blade has no returning throw within its rules in the model
// (docs/validation.md §5): its file's best throw is flown to the ground, and the same trends
// must hold until it lands.
#include <gtest/gtest.h>

#include <string>

#include "boomerang/flight/simulation.h"
#include "boomerang/model/attitude.h"
#include "boomerang/model/state.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// The mean of a sample quantity over [t0, t1]: the spin and the bank wobble at the spin's
// harmonics, so they are compared as averages over a fifth of a second.
template <typename F>
double MeanOver(const FlightResult& r, double t0, double t1, const F& value) {
  double sum = 0.0;
  int n = 0;
  for (const FlightSample& s : r.samples) {
    if (s.time < t0 || s.time > t1) continue;
    sum += value(s);
    ++n;
  }
  EXPECT_GT(n, 0);
  return sum / n;
}

double Speed(const FlightSample& s) { return VelocityInertial(s.state).norm(); }
double Spin(const FlightSample& s) { return std::abs(OmegaBody(s.state)(2)); }
// The bank: the angle of the disc to the horizontal, i.e. of its normal to the vertical.
double BankDegrees(const FlightSample& s) {
  const Eigen::Matrix3d r_bi =
      RotationBodyFromInertial<double>(AttitudeQuaternion(s.state).normalized());
  return RadiansToDegrees(std::acos(std::abs(r_bi.row(2)(2))));
}

class SportProblem : public ::testing::TestWithParam<std::string> {};

// Speed, spin and bank fall between the first and the last fifth of a second of [0, t_end].
void ExpectSpeedSpinAndBankFall(const FlightResult& r, double t_end) {
  const auto early = [&](auto value) { return MeanOver(r, 0.0, 0.2, value); };
  const auto late = [&](auto value) { return MeanOver(r, t_end - 0.2, t_end, value); };
  EXPECT_LT(late(Speed), early(Speed));
  EXPECT_LT(late(Spin), early(Spin));
  EXPECT_LT(late(BankDegrees), early(BankDegrees));
}

TEST_P(SportProblem, ComesBackWithSpeedSpinAndBankFalling) {
  const Problem p = testing::LoadShippedProblem(GetParam());
  const FlightResult r = Simulate(p);
  ASSERT_EQ(r.return_point.kind, ReturnKind::kClosestApproach) << r.Message();
  // Back to the hand: within the default catch radius (dispersion.catch_radius_m), the
  // answer's throw being given to the file's digits.
  EXPECT_LT(r.return_point.miss_distance, 2.0);
  EXPECT_GE(r.outbound_range, p.optimization.min_range - 0.1);
  ExpectSpeedSpinAndBankFall(r, r.return_point.time);
}

INSTANTIATE_TEST_SUITE_P(Shipped, SportProblem,
                         ::testing::Values("sport_v.toml", "sport_v_wind.toml"));

TEST(SportProblem, TheTriBladesBestThrowLosesSpeedSpinAndBankUntilItLands) {
  const FlightResult r = Simulate(testing::LoadShippedProblem("sport_tri_blade.toml"));
  EXPECT_EQ(r.end_reason, FlightEndReason::kLanded) << r.Message();
  ExpectSpeedSpinAndBankFall(r, r.flight_time);
}

TEST(SportProblem, TheVGoesOutTheTwentyToFortyMetresOfASportThrow) {
  for (const char* file : {"sport_v.toml", "sport_v_wind.toml"}) {
    const FlightResult r = Simulate(testing::LoadShippedProblem(file));
    EXPECT_GE(r.outbound_range, 20.0 - 0.1) << file;
    EXPECT_LE(r.outbound_range, 40.0) << file;
  }
}

}  // namespace
}  // namespace boomerang
