// The family's report in words (src/cli/family_report.h), on a family built by hand, so that its
// figures are known exactly.
#include "cli/family_report.h"

#include <gtest/gtest.h>

#include <string>

#include "boomerang/core/units.h"
#include "boomerang/family/family_choice.h"
#include "test_problems.h"

namespace boomerang::cli {
namespace {

// Three members inside the throwers' 30-70 deg to the right of the wind, the middle one with the
// extreme layover and elevation: the band's ranges are over all three, not its two ends.
TEST(FamilyReport, TheThrowersBandSpansEveryMemberInsideIt) {
  ReturnFamilySummary f;
  f.problem = testing::LoadShippedProblem("paper_wind.toml");
  ASSERT_GT(f.problem.environment.wind_speed, 0.0);
  ASSERT_EQ(f.problem.boomerang.handedness, Handedness::kRight);
  ASSERT_FALSE(f.problem.throw_parameters.attitude_zxz.has_value());
  f.termination_type = FamilyTermination::kTraced;
  f.free_parameters = {ThrowParameter::kAzimuth, ThrowParameter::kLayover,
                       ThrowParameter::kElevation};
  const double right_of_wind_deg[] = {40.0, 50.0, 60.0};
  const double layover_deg[] = {12.0, 25.0, 10.0};
  const double elevation_deg[] = {14.0, 9.0, 16.0};
  for (int k = 0; k < 3; ++k) {
    ReturnFamilyMember m;
    m.throw_parameters = f.problem.throw_parameters;
    // Azimuths grow to the left: the right of the wind is wind_from minus the angle.
    m.throw_parameters.azimuth =
        f.problem.environment.wind_from - DegreesToRadians(right_of_wind_deg[k]);
    m.throw_parameters.layover = DegreesToRadians(layover_deg[k]);
    m.throw_parameters.elevation = DegreesToRadians(elevation_deg[k]);
    f.members.push_back(m);
  }
  f.start_member = 0;
  const std::string text = FamilyText(f);
  EXPECT_NE(text.find("The throwers' 30-70 deg to the right of the wind: #0-#2 (layover "
                      "10.0-25.0 deg, elevation 9.0-16.0 deg)."),
            std::string::npos)
      << text;
}

// Members whose scattered throws or own flight a limit or Ctrl-C cut short: their catch
// probability is "unknown" (null in JSON), never 0 %, their flight's figures are not shown as
// the throw's, and no preference picks them over a member whose figures are known (issue 27).
TEST(FamilyReport, WhatALimitCutShortIsUnknownNeverZero) {
  ReturnFamilySummary f;
  f.problem = testing::LoadShippedProblem("paper_wind.toml");
  f.termination_type = FamilyTermination::kTimeLimit;
  f.message = "the time limit passed";
  f.free_parameters = {ThrowParameter::kAzimuth, ThrowParameter::kLayover,
                       ThrowParameter::kElevation};
  for (int k = 0; k < 3; ++k) {
    ReturnFamilyMember m;
    m.throw_parameters = f.problem.throw_parameters;
    m.flight.end_reason = FlightEndReason::kLanded;
    m.flight.return_point.kind = ReturnKind::kClosestApproach;
    m.flight.return_point.ground_speed = 10.0 - k;  // the last would be the gentlest catch
    f.members.push_back(m);
  }
  f.members[0].forgiveness.catch_probability = WilsonInterval(150, 200);
  f.members[0].forgiveness.rms_miss = 1.5;
  // #1 was never scattered; #2's own flight was cut (its catch speed is not the throw's).
  f.members[2].flight.end_reason = FlightEndReason::kDeadlinePassed;
  f.start_member = 0;
  f.curves.push_back({f.free_parameters, {}, 0, 3, {}});

  const std::string text = FamilyText(f);
  EXPECT_NE(text.find("75.0 %"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.0 %"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown"), std::string::npos) << text;
  EXPECT_NE(text.find("flight cut short: unknown"), std::string::npos) << text;

  const nlohmann::ordered_json j = FamilyJson(f);
  const auto& members = j.at("members");
  EXPECT_FALSE(members[0].at("forgiveness").at("catch_probability").is_null());
  EXPECT_EQ(members[0].at("forgiveness").at("rms_miss"), 1.5);
  EXPECT_TRUE(members[1].at("forgiveness").at("catch_probability").is_null());
  EXPECT_TRUE(members[1].at("forgiveness").at("rms_miss").is_null());
  EXPECT_EQ(members[1].at("flight").at("cut_short"), false);
  EXPECT_EQ(members[2].at("flight").at("cut_short"), true);
  EXPECT_FALSE(members[2].at("flight").contains("catch_speed"));

  EXPECT_EQ(PreferredMember(f, FamilyPreference::kMostForgiving), 0);
  EXPECT_EQ(PreferredMember(f, FamilyPreference::kGentlestCatch), 1)
      << "the cut flight's catch speed is no figure of its throw";
}

}  // namespace
}  // namespace boomerang::cli
