// `boomerang fit`'s least squares (fit/fit.h): a synthetic track flown with known values of
// lift_scale, drag_scale, mass and the throw's speed, thinned to 50 samples per second, is fitted
// from a start away from them. With noise, the estimates fall within three of their reported
// standard errors; without, they are the truth to the solution's own residual.
#include "boomerang/fit/fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "boomerang/fit/fit_problem.h"
#include "synthetic_track.h"

namespace boomerang {
namespace {

struct Truth {
  const char* key;
  double value;  // in the key's file unit
  double lower, upper;
};

// Every one away from the start (FitTestProblem: scales 1, 0.130 kg, 25 m/s) by 5 to 15 %.
const Truth kTruth[] = {
    {"aerodynamics.lift_scale", 1.1, 0.5, 1.5},
    {"aerodynamics.drag_scale", 0.85, 0.5, 1.5},
    {"boomerang.mass", 0.140, 0.08, 0.2},
    {"throw.speed", 26.0, 15.0, 35.0},
};

Problem TrueProblem() {
  Problem p = testing::FitTestProblem();
  for (const Truth& t : kTruth) FindProblemKey(t.key)->SetInUnit(t.value, &p);
  return p;
}

FitProblem FitOf(const ObservedTrack& track, double sigma_m) {
  FitProblem fit;
  fit.problem = testing::FitTestProblem();
  fit.flights = {track};
  for (const Truth& t : kTruth) {
    const ProblemKey* key = FindProblemKey(t.key);
    fit.bounds.push_back({t.key, key->ToSi(t.lower), key->ToSi(t.upper), "test"});
  }
  for (ObservedColumn c : track.columns) fit.sigma[static_cast<int>(c)] = sigma_m;
  return fit;
}

const FittedValue& Named(const FitSummary& summary, const std::string& name) {
  for (const FittedValue& p : summary.parameters) {
    if (p.name == name) return p;
  }
  ADD_FAILURE() << name << " not fitted";
  return summary.parameters.front();
}

TEST(Fit, ANoisyTrackGivesEstimatesWithinThreeStandardErrorsOfTheTruth) {
  constexpr double kNoise = 0.03;  // 3 cm, a motion-capture track's
  const FitSummary summary = Fit(FitOf(testing::SyntheticTrack(TrueProblem(), kNoise), kNoise));
  ASSERT_TRUE(summary.converged) << summary.termination;
  EXPECT_TRUE(summary.flights_complete);
  ASSERT_EQ(summary.parameters.size(), 4u);
  for (const Truth& t : kTruth) {
    const FittedValue& p = Named(summary, t.key);
    EXPECT_GT(p.standard_error, 0.0) << t.key;
    EXPECT_FALSE(p.at_bound) << t.key;
    // Three standard errors: the brief's bound, a 0.3 % chance per value for a Gaussian error.
    EXPECT_NEAR(p.value, t.value, 3.0 * p.standard_error) << t.key;
  }
  // With the noise's own sigma the whitened residuals have unit variance: chi-squared over its
  // degrees of freedom d is 1 +- sqrt(2 / d) (one standard deviation); five of them here.
  const double d = summary.degrees_of_freedom;
  EXPECT_NEAR(summary.reduced_chi_squared, 1.0, 5.0 * std::sqrt(2.0 / d));
  ASSERT_EQ(summary.residuals.size(), 3u);
  for (const ColumnFit& c : summary.residuals) {
    // Each column's RMS is the noise's 3 cm to its sampling error, sqrt(1 / (2 n)) relative for
    // n rows, taken five times.
    EXPECT_NEAR(c.rms, kNoise, 5.0 * kNoise * std::sqrt(0.5 / c.count));
  }
  EXPECT_EQ(summary.correlations.rows(), 4);
}

TEST(Fit, ANoiseFreeTrackGivesTheTruthToTheSolutionsResidual) {
  const FitSummary summary = Fit(FitOf(testing::SyntheticTrack(TrueProblem(), 0.0), 0.03));
  ASSERT_TRUE(summary.converged) << summary.termination;
  // The fit's flight is the track's own (the same RK4 steps, the model's parameters in Jets), so
  // its residual at the truth is rounding: the fit must get near it. 1e-6 of a sigma is 30 nm.
  const double residual = std::sqrt(summary.chi_squared);
  EXPECT_LT(residual, 1e-6);
  for (const Truth& t : kTruth) {
    const FittedValue& p = Named(summary, t.key);
    // To first order the estimate's error delta solves J delta = r, so by Cauchy-Schwarz
    // |delta_i| <= sqrt(cov_ii) |r| = standard_error |r|; twice that for the second order, and
    // 1e-12 relative for the rounding of the values themselves.
    EXPECT_NEAR(p.value, t.value, 2.0 * p.standard_error * residual + 1e-12 * t.value) << t.key;
  }
}

TEST(Fit, AKeyTheFlightCannotDifferentiateIsRefusedByName) {
  FitProblem fit = FitOf(testing::SyntheticTrack(TrueProblem(), 0.0), 0.03);
  fit.bounds.push_back({"boomerang.arm_length", 0.2, 0.4, "a.toml:7"});
  std::string error;
  EXPECT_FALSE(IsValidForFit(fit, &error));
  EXPECT_NE(error.find("a.toml:7: fit.bounds: \"boomerang.arm_length\" cannot be fitted"),
            std::string::npos)
      << error;
}

TEST(Fit, BoundsThatExcludeTheStartAreRefused) {
  FitProblem fit = FitOf(testing::SyntheticTrack(TrueProblem(), 0.0), 0.03);
  fit.bounds.back().lower_si = 30.0;  // throw.speed starts at 25 m/s
  std::string error;
  EXPECT_FALSE(IsValidForFit(fit, &error));
  EXPECT_NE(error.find("excludes the start 25 m/s"), std::string::npos) << error;
}

TEST(Fit, AThrowKeyIsFittedPerFlightAndTheOthersAreShared) {
  FitProblem fit = FitOf(testing::SyntheticTrack(TrueProblem(), 0.0), 0.03);
  fit.flights.push_back(fit.flights.front());
  const std::vector<FreeValue> values = FreeValuesOf(fit);
  ASSERT_EQ(values.size(), 5u);
  EXPECT_EQ(FreeValueName(values[0], 2), "aerodynamics.lift_scale");
  EXPECT_EQ(FreeValueName(values[3], 2), "throw.speed[1]");
  EXPECT_EQ(FreeValueName(values[4], 2), "throw.speed[2]");
}

}  // namespace
}  // namespace boomerang
