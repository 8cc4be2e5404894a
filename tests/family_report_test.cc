// The family's report in words (src/cli/family_report.h), on a family built by hand, so that its
// figures are known exactly.
#include "cli/family_report.h"

#include <gtest/gtest.h>

#include <string>

#include "boomerang/core/units.h"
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

}  // namespace
}  // namespace boomerang::cli
