// The trends of the paper's Figure 9 (model.md §5), from the shipped problem files: the four
// flights differ from the standard in one parameter each, and each difference must move the
// flight the way the paper reports.
#include <gtest/gtest.h>

#include "boomerang/flight/simulation.h"
#include "test_problems.h"

namespace boomerang {
namespace {

FlightResult Fly(const std::string& name) { return Simulate(testing::LoadShippedProblem(name)); }

class PaperFigure9 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { standard_ = new FlightResult(Fly("paper_standard.toml")); }
  static void TearDownTestSuite() { delete standard_; }
  static FlightResult* standard_;
};
FlightResult* PaperFigure9::standard_ = nullptr;

// Every flight turns back towards the thrower after its outbound leg and lands closer to the
// thrower than its farthest point: "a trajectory almost circular is obtained". (The larger-lift
// flight lands on its way back, before its closest approach.)
TEST_F(PaperFigure9, TheFourFlightsLoopBackAndLand) {
  for (const char* name : {"paper_standard.toml", "paper_larger_lift.toml",
                           "paper_lower_elevation.toml", "paper_lower_inclination.toml"}) {
    const FlightResult r = Fly(name);
    EXPECT_EQ(r.end_reason, FlightEndReason::kLanded) << name;
    EXPECT_TRUE(r.reached_outbound_peak) << name;
    EXPECT_LT(r.return_point.miss_distance, r.max_range) << name << ": it must come back";
  }
}

// "When the lift coefficient is bigger, the trajectory becomes tight."
TEST_F(PaperFigure9, LargerLiftCoefficientGivesASmallerHorizontalExtent) {
  EXPECT_LT(Fly("paper_larger_lift.toml").max_range, standard_->max_range);
}

// "When the initial speed angle is lower, the boomerang doesn't reach the same altitude."
TEST_F(PaperFigure9, LowerElevationGivesALowerApex) {
  EXPECT_LT(Fly("paper_lower_elevation.toml").max_height, standard_->max_height);
}

// "When the inclination i is lower, the boomerang goes high in the sky before going down."
TEST_F(PaperFigure9, LowerInclinationGivesAHigherApex) {
  EXPECT_GT(Fly("paper_lower_inclination.toml").max_height, standard_->max_height);
}

}  // namespace
}  // namespace boomerang
