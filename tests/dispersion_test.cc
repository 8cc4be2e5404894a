// Monte Carlo dispersion: the sampler, the statistics, determinism across threads, the match
// with the linearised covariance, and the robust objective.
#include "boomerang/dispersion/dispersion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "boomerang/core/units.h"
#include "boomerang/dispersion/dispersion_sampler.h"
#include "boomerang/flight/return_point_shift.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/objective/throw_objective.h"
#include "boomerang/search/optimizer.h"
#include "cli/dispersion_report.h"
#include "jacobian_check.h"
#include "simulated_clock.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// Scatter of every kind that the paper's attitude_zxz throw allows.
DispersionSpec EveryThrowAndAirScatter(double scale) {
  DispersionSpec spec;
  spec.release_height_sd = 0.05 * scale;
  spec.speed_sd = 0.5 * scale;
  spec.elevation_sd = DegreesToRadians(1.0) * scale;
  spec.azimuth_sd = DegreesToRadians(1.0) * scale;
  spec.spin_rate_sd = RevPerSecondToRadPerSecond(0.3) * scale;
  spec.wind_speed_sd = 0.3 * scale;
  spec.wind_direction_sd = DegreesToRadians(5.0) * scale;
  spec.gust_horizontal_sd = 0.3 * scale;
  spec.gust_vertical_sd = 0.1 * scale;
  return spec;
}

Problem WindyPaperProblem() {
  Problem p = testing::PaperStandardProblem();
  p.environment.wind_speed = 1.0;  // so that the wind direction's scatter acts
  p.environment.wind_from = DegreesToRadians(30.0);
  return p;
}

TEST(DispersionSampler, DrawsIndependentStandardNormals) {
  constexpr int kN = 20000;
  std::array<double, kScatterSourceCount> sum{}, sum_squares{};
  double cross = 0.0;  // neighbours in a Box-Muller pair: the likeliest to be correlated
  for (int k = 0; k < kN; ++k) {
    const auto z = StandardNormalDraws(7, k);
    for (int i = 0; i < kScatterSourceCount; ++i) {
      sum[i] += z[i];
      sum_squares[i] += z[i] * z[i];
    }
    cross += z[0] * z[1];
  }
  // Four standard errors: the mean's is 1/sqrt(N), the variance's sqrt(2/(N-1)), the product's
  // 1/sqrt(N).
  for (int i = 0; i < kScatterSourceCount; ++i) {
    const double mean = sum[i] / kN;
    const double variance = (sum_squares[i] - kN * mean * mean) / (kN - 1);
    EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(kN)) << i;
    EXPECT_NEAR(variance, 1.0, 4.0 * std::sqrt(2.0 / (kN - 1))) << i;
  }
  // The product of two independent standard normals has mean 0 and variance 1: four standard
  // errors 1/sqrt(N) of its mean, a 6e-5 chance of a false alarm.
  EXPECT_NEAR(cross / kN, 0.0, 4.0 / std::sqrt(kN));
}

TEST(DispersionSampler, SampleDependsOnlyOnSeedAndIndex) {
  const DispersionSpec spec = EveryThrowAndAirScatter(1.0);
  const ScatterDraw a = DrawScatter(spec, 3, 17);
  const ScatterDraw b = DrawScatter(spec, 3, 17);
  EXPECT_EQ(a.error, b.error);
  EXPECT_NE(a.error, DrawScatter(spec, 4, 17).error);
  EXPECT_NE(a.error, DrawScatter(spec, 3, 18).error);
  // A source's draw does not depend on the other sources' standard deviations.
  DispersionSpec speed_only;
  speed_only.speed_sd = spec.speed_sd;
  EXPECT_EQ(DrawScatter(speed_only, 3, 17)[ScatterSource::kSpeed], a[ScatterSource::kSpeed]);
  EXPECT_EQ(DrawScatter(speed_only, 3, 17)[ScatterSource::kElevation], 0.0);
}

TEST(Dispersion, ZeroScatterGivesTheNominalFlightExactly) {
  const Problem problem = WindyPaperProblem();
  DispersionSpec spec;
  spec.samples = 4;
  const DispersionResult r = RunDispersion(problem, spec);
  // The dispersion flies at its own tolerance, not the problem's: the same throw flown so.
  Problem at_dispersion_tolerance = problem;
  at_dispersion_tolerance.simulation.integrator_tolerance =
      DispersionIntegratorTolerance(problem, spec);
  ASSERT_NE(at_dispersion_tolerance.simulation.integrator_tolerance,
            problem.simulation.integrator_tolerance);
  const FlightResult nominal = Simulate(at_dispersion_tolerance, ReturnPointOnly({}));
  EXPECT_EQ(r.nominal_return.position, nominal.return_point.position);
  ASSERT_EQ(r.samples.size(), 4u);
  for (const DispersionSampleOutcome& s : r.samples) {
    EXPECT_EQ(s.return_point.position, nominal.return_point.position);
    EXPECT_EQ(s.return_point.time, nominal.return_point.time);
    EXPECT_EQ(s.end_reason, nominal.end_reason);
  }
  EXPECT_EQ(r.mean_return_point, nominal.return_point.position);
  EXPECT_EQ(r.return_point_covariance, Eigen::Matrix3d::Zero());
  EXPECT_EQ(r.horizontal_ellipses[0].semi_major, 0.0);
  EXPECT_TRUE(r.sensitivities.empty());
}

TEST(Dispersion, OneAndTwoThreadsGiveIdenticalResults) {
  const Problem problem = WindyPaperProblem();
  DispersionSpec spec = EveryThrowAndAirScatter(1.0);
  spec.samples = 60;
  spec.seed = 11;
  DispersionOptions one, two;
  one.num_threads = 1;
  two.num_threads = 2;
  const DispersionResult a = RunDispersion(problem, spec, one);
  const DispersionResult b = RunDispersion(problem, spec, two);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].return_point.position, b.samples[k].return_point.position) << k;
    EXPECT_EQ(a.samples[k].throw_parameters.speed, b.samples[k].throw_parameters.speed) << k;
    EXPECT_EQ(a.samples[k].caught, b.samples[k].caught) << k;
  }
  EXPECT_EQ(a.mean_return_point, b.mean_return_point);
  EXPECT_EQ(a.return_point_covariance, b.return_point_covariance);
  EXPECT_EQ(a.catch_probability.successes, b.catch_probability.successes);
  EXPECT_EQ(a.horizontal_ellipses[2].semi_major, b.horizontal_ellipses[2].semi_major);
  ASSERT_EQ(a.sensitivities.size(), b.sensitivities.size());
  for (std::size_t i = 0; i < a.sensitivities.size(); ++i) {
    EXPECT_EQ(a.sensitivities[i].source, b.sensitivities[i].source);
    EXPECT_EQ(a.sensitivities[i].shift_per_sigma, b.sensitivities[i].shift_per_sigma);
  }
  // More samples extend the sequence: the first ones stay the same.
  spec.samples = 80;
  const DispersionResult c = RunDispersion(problem, spec, two);
  EXPECT_EQ(c.samples[59].return_point.position, a.samples[59].return_point.position);
}

// Unset, the dispersion's tolerance is the model's default; a spec's own value wins.
TEST(Dispersion, TheToleranceIsTheSpecsOrTheModelsDefault) {
  const Problem paper = testing::PaperStandardProblem();
  const Problem blade_elements = testing::LoadShippedProblem("sport_v.toml");
  ASSERT_EQ(blade_elements.aerodynamics.model, AerodynamicModel::kBladeElement);
  DispersionSpec spec;
  EXPECT_EQ(DispersionIntegratorTolerance(paper, spec),
            DispersionSpec::kSmoothLoadsIntegratorTolerance);
  EXPECT_EQ(DispersionIntegratorTolerance(blade_elements, spec),
            DispersionSpec::kBladeElementIntegratorTolerance);
  Problem averaged = blade_elements;
  averaged.aerodynamics.model = AerodynamicModel::kAveraged;
  EXPECT_EQ(DispersionIntegratorTolerance(averaged, spec),
            DispersionSpec::kSmoothLoadsIntegratorTolerance);
  spec.integrator_tolerance = 1e-7;
  EXPECT_EQ(DispersionIntegratorTolerance(blade_elements, spec), 1e-7);
  EXPECT_EQ(DispersionIntegratorTolerance(paper, spec), 1e-7);
}

// The default tolerance is chosen for the dispersion's figures, which are statistics
// (docs/dispersion.md): the integration must change no sample's verdict, and what it adds to the
// mean return point and to the RMS miss must stay below a tenth of their sampling error at
// 10 000 samples. On the blade-element sport V under the throwers' scatter, the samples of a run
// at the default are flown again at the problem's 1e-8 (whose own error is below 0.1 mm,
// docs/performance.md) and paired. The errors' mean is the bias: it is estimated with its own
// standard error from n samples, and the test fails when the estimate exceeds the bound by more
// than three of those (a bias clearly above it). That check can only see a bias at the bound if
// its own allowance is smaller, 3 sd(error) / sqrt(48) < sd(spread) / 1000 per axis: a
// requirement on the errors' scatter (sd(error) < 0.0023 sd(spread)), so the test fails too when
// the errors scatter that much, as one return jumping to another closest approach, metres away,
// makes them.
TEST(Dispersion, TheDefaultToleranceBiasesTheStatisticsByLessThanATenthOfTheirSamplingError) {
  const Problem problem = testing::LoadShippedProblem("sport_v.toml");
  ASSERT_LE(problem.simulation.integrator_tolerance, 1e-8);
  DispersionSpec spec = testing::SportThrowersScatter();
  spec.samples = 48;
  const DispersionResult r = RunDispersion(problem, spec);
  ASSERT_EQ(r.flown_samples, spec.samples);
  ASSERT_EQ(r.used_samples, spec.samples);
  // The run flew at the model's default: its first sample, flown again so, to the bit.
  Problem at_default = ScatteredProblem(problem, DrawScatter(spec, spec.seed, 0));
  at_default.simulation.integrator_tolerance = DispersionSpec::kBladeElementIntegratorTolerance;
  EXPECT_EQ(Simulate(at_default, ReturnPointOnly({})).return_point.position,
            r.samples[0].return_point.position);

  const int n = spec.samples;
  std::vector<Eigen::Vector3d> reference(n), reference_miss(n), difference(n);
  std::vector<double> miss_squared_difference(n);
  Eigen::Vector3d reference_mean = Eigen::Vector3d::Zero(), bias = Eigen::Vector3d::Zero();
  double reference_mean_square = 0.0, miss_squared_bias = 0.0;
  for (int k = 0; k < n; ++k) {
    const DispersionSampleOutcome& s = r.samples[k];
    const Problem exact = ScatteredProblem(problem, DrawScatter(spec, spec.seed, s.index));
    const ReturnPoint p = Simulate(exact, ReturnPointOnly({})).return_point;
    ASSERT_EQ(p.kind, s.return_point.kind) << k;
    EXPECT_EQ(p.miss_distance <= spec.catch_radius && p.kind == ReturnKind::kClosestApproach,
              s.caught)
        << k;
    reference[k] = p.position;
    reference_miss[k] = p.miss_vector;
    difference[k] = s.return_point.position - p.position;
    miss_squared_difference[k] =
        s.return_point.miss_vector.squaredNorm() - p.miss_vector.squaredNorm();
    reference_mean += p.position / n;
    bias += difference[k] / n;
    reference_mean_square += p.miss_vector.squaredNorm() / n;
    miss_squared_bias += miss_squared_difference[k] / n;
  }
  Eigen::Vector3d spread_variance = Eigen::Vector3d::Zero(),
                  difference_variance = Eigen::Vector3d::Zero();
  double miss_squared_variance = 0.0, miss_squared_difference_variance = 0.0;
  for (int k = 0; k < n; ++k) {
    spread_variance += (reference[k] - reference_mean).cwiseAbs2() / (n - 1);
    difference_variance += (difference[k] - bias).cwiseAbs2() / (n - 1);
    const double d = reference_miss[k].squaredNorm() - reference_mean_square;
    miss_squared_variance += d * d / (n - 1);
    const double e = miss_squared_difference[k] - miss_squared_bias;
    miss_squared_difference_variance += e * e / (n - 1);
  }
  constexpr double kLargeRun = 10'000;
  for (int axis = 0; axis < 2; ++axis) {
    const double bound = 0.1 * std::sqrt(spread_variance(axis) / kLargeRun);
    const double estimate_error = std::sqrt(difference_variance(axis) / n);
    // The power of the check below, which bounds the errors' scatter (see above).
    EXPECT_LT(3.0 * estimate_error, bound)
        << "axis " << axis << ": the errors scatter too much for the bias to be bounded";
    EXPECT_LT(std::abs(bias(axis)), bound + 3.0 * estimate_error) << axis;
  }
  // The RMS miss by the delta method: d(RMS) = d(mean square) / (2 RMS).
  const double rms = std::sqrt(reference_mean_square);
  const double rms_bound = 0.1 * std::sqrt(miss_squared_variance / kLargeRun) / (2.0 * rms);
  const double rms_estimate_error = std::sqrt(miss_squared_difference_variance / n) / (2.0 * rms);
  ASSERT_LT(3.0 * rms_estimate_error, rms_bound);
  EXPECT_LT(std::abs(miss_squared_bias / (2.0 * rms)), rms_bound + 3.0 * rms_estimate_error);
}

// A stop (Ctrl-C's flag here, raised by the progress callback after ten samples on one thread)
// ends the run where it is: the figures are over the samples flown, said as such, and the
// samples not flown count nowhere.
TEST(Dispersion, AStopEndsTheRunAndTheFiguresAreOverTheSamplesFlown) {
  const Problem problem = WindyPaperProblem();
  DispersionSpec spec = EveryThrowAndAirScatter(1.0);
  spec.samples = 60;
  std::atomic<bool> interrupt{false};
  DispersionOptions options;
  options.num_threads = 1;
  options.stop.interrupt = &interrupt;
  long last = 0;
  options.progress = [&](long flown, long total) {
    EXPECT_EQ(flown, last + 1);
    EXPECT_EQ(total, 60);
    last = flown;
    if (flown == 10) interrupt = true;
  };
  const DispersionResult r = RunDispersion(problem, spec, options);
  EXPECT_EQ(r.stopped_by, StopReason::kInterrupt);
  EXPECT_EQ(r.flown_samples, 10);
  EXPECT_EQ(r.catch_probability.trials, 10);
  EXPECT_EQ(r.used_samples + r.failed_samples, 10);
  EXPECT_TRUE(r.sensitivities.empty());
  long flown = 0;
  for (const DispersionSampleOutcome& s : r.samples) flown += s.flown ? 1 : 0;
  EXPECT_EQ(flown, 10);
  // The first ten are the same throws as in a whole run.
  options.stop.interrupt = nullptr;
  options.progress = nullptr;
  const DispersionResult whole = RunDispersion(problem, spec, options);
  EXPECT_EQ(whole.stopped_by, StopReason::kNone);
  EXPECT_EQ(whole.flown_samples, 60);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(r.samples[k].return_point.position, whole.samples[k].return_point.position) << k;
  }
}

// simulation.max_wall_time bounds a whole dispersion run, not each of its flights: on a clock
// that advances a second per reading, a 3 s limit leaves room for few samples of 60.
TEST(Dispersion, MaxWallTimeBoundsTheWholeRun) {
  Problem problem = WindyPaperProblem();
  problem.simulation.max_wall_time = 3.0;
  DispersionSpec spec = EveryThrowAndAirScatter(1.0);
  spec.samples = 60;
  testing::SimulatedClock clock(1.0);
  DispersionOptions options;
  options.num_threads = 1;
  options.clock = &clock;
  const DispersionResult r = RunDispersion(problem, spec, options);
  EXPECT_EQ(r.stopped_by, StopReason::kDeadline);
  EXPECT_LT(r.flown_samples, 60);
  // The reading that passed the limit, the flight's own reading of it in Simulate, the last one.
  EXPECT_LE(r.wall_time_s, 3.0 + 3.0);
}

// With small scatter the return point is linear in the errors, so its covariance is
// J Sigma J^T (J by central differences with a step far below the scatter). The sample
// covariance differs from it by sampling error only: a variance estimate's standard error is
// sqrt(2/(N-1)) relative, a covariance's sqrt((S_xx S_yy + S_xy^2)/(N-1)); we allow four.
TEST(Dispersion, SmallScatterCovarianceMatchesTheLinearisedOne) {
  const Problem problem = WindyPaperProblem();
  DispersionSpec spec = EveryThrowAndAirScatter(0.1);
  spec.samples = 1000;
  const DispersionResult r = RunDispersion(problem, spec);
  ASSERT_EQ(r.used_samples, spec.samples);

  Eigen::Matrix3d linear = Eigen::Matrix3d::Zero();
  for (int i = 0; i < kScatterSourceCount; ++i) {
    const auto source = static_cast<ScatterSource>(i);
    const double sd = StandardDeviation(spec, source);
    if (sd == 0.0) continue;
    const double h = 1e-3 * sd;
    ScatterDraw plus, minus;
    plus[source] = h;
    minus[source] = -h;
    const Eigen::Vector3d derivative =
        (Simulate(ScatteredProblem(problem, plus), ReturnPointOnly({})).return_point.position -
         Simulate(ScatteredProblem(problem, minus), ReturnPointOnly({})).return_point.position) /
        (2.0 * h);
    linear += sd * sd * derivative * derivative.transpose();
  }
  const double n = spec.samples;
  const Eigen::Matrix3d& s = r.return_point_covariance;
  // Four of the heading's standard errors: a variance's sqrt(2/(N-1)) relative, a covariance's
  // sqrt((S_ii S_jj + S_ij^2)/(N-1)), both for normal return points (linear in normal draws).
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s(i, i) / linear(i, i), 1.0, 4.0 * std::sqrt(2.0 / (n - 1.0))) << i;
    for (int j = 0; j < i; ++j) {
      const double se =
          std::sqrt((linear(i, i) * linear(j, j) + linear(i, j) * linear(i, j)) / (n - 1.0));
      EXPECT_NEAR(s(i, j), linear(i, j), 4.0 * se) << i << "," << j;
    }
  }
  // The mean is the nominal return point within four standard errors of a mean.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.mean_return_point(i), r.nominal_return.position(i),
                4.0 * std::sqrt(linear(i, i) / n))
        << i;
  }
}

// A source whose -1 sd throw cannot fly (the release moved below the ground) has no central
// difference: it is listed as not measured, with no shift, and the others share the variance.
TEST(Dispersion, ASourceWhoseFlightFailsIsNotMeasured) {
  const Problem problem = WindyPaperProblem();
  DispersionSpec spec;
  spec.speed_sd = 0.5;
  spec.elevation_sd = DegreesToRadians(1.0);
  spec.release_height_sd = problem.throw_parameters.release_height + 0.5;
  spec.samples = 4;
  const DispersionResult r = RunDispersion(problem, spec);
  ASSERT_EQ(r.sensitivities.size(), 3u);
  double shares = 0.0;
  for (const ScatterSensitivity& s : r.sensitivities) {
    if (s.source == ScatterSource::kReleaseHeight) {
      EXPECT_FALSE(s.measured);
      EXPECT_EQ(s.shift_per_sigma, Eigen::Vector3d::Zero());
      EXPECT_EQ(s.horizontal_variance, 0.0);
      EXPECT_EQ(s.share, 0.0);
    } else {
      EXPECT_TRUE(s.measured);
      EXPECT_GT(s.share, 0.0);
    }
    shares += s.share;
  }
  EXPECT_DOUBLE_EQ(shares, 1.0);
}

TEST(Dispersion, EllipseAxesAndOrientationOfARotatedCovariance) {
  const double angle = DegreesToRadians(30.0);
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Eigen::Matrix2d covariance =
      rotation * Eigen::Vector2d(4.0, 1.0).asDiagonal() * rotation.transpose();
  for (double n : {1.0, 2.0, 3.0}) {
    const ErrorEllipse e = ErrorEllipseFor(covariance, Eigen::Vector2d(1, 2), n);
    // Exact in exact arithmetic; the O(4) entries round to ~1e-15, which moves the eigenvalues
    // and the angle by about as much (the gap is 3): 1e-12 bounds it with a margin.
    EXPECT_NEAR(e.semi_major, 2.0 * n, 1e-12);
    EXPECT_NEAR(e.semi_minor, 1.0 * n, 1e-12);
    EXPECT_NEAR(e.orientation, angle, 1e-12);
    EXPECT_EQ(e.center, Eigen::Vector2d(1, 2));
    EXPECT_DOUBLE_EQ(e.gaussian_probability, 1.0 - std::exp(-n * n / 2.0));
  }
  // Round: any orientation; a major axis along Y is +90 deg, not -90. Exact: mean 5, radius
  // hypot(-4, 0) = 4, sqrt(9) = 3, and atan2(+0, -8) / 2 is the rounded pi halved, kPi / 2.
  const ErrorEllipse along_y =
      ErrorEllipseFor(Eigen::Vector2d(1.0, 9.0).asDiagonal(), Eigen::Vector2d::Zero(), 1.0);
  EXPECT_NEAR(along_y.orientation, kPi / 2.0, 1e-15);
  EXPECT_NEAR(along_y.semi_major, 3.0, 1e-15);
}

// The Wilson interval's closed forms at the ends, its symmetry, and that it holds the estimate.
TEST(Dispersion, WilsonIntervalEndsAndSymmetry) {
  const double z2 = kZ95 * kZ95;
  // The closed forms are the interval's own algebra at p = 0 and 1 (and p -> 1 - p): about ten
  // roundings of values below 1 on either side, ~6 u = 7e-16 at worst counted (u = 2^-53;
  // differences such as 1 - b.upper are exact by Sterbenz).
  const ProportionEstimate none = WilsonInterval(0, 50);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, z2 / (50.0 + z2), 1e-15);
  const ProportionEstimate all = WilsonInterval(50, 50);
  EXPECT_EQ(all.upper, 1.0);
  EXPECT_NEAR(all.lower, 50.0 / (50.0 + z2), 1e-15);
  const ProportionEstimate a = WilsonInterval(13, 40);
  const ProportionEstimate b = WilsonInterval(27, 40);
  // The Wilson interval's symmetric form, p -> 1 - p: the ~7e-16 counted above.
  EXPECT_NEAR(a.lower, 1.0 - b.upper, 1e-15);
  EXPECT_LT(a.lower, a.estimate);
  EXPECT_GT(a.upper, a.estimate);
  // kZ95 is the 97.5 % quantile to 16 digits (times erf's slope 0.12 there, below 1e-16), and
  // erf and the division round by a few u: ~3e-16, which 1e-9 bounds with a wide margin.
  EXPECT_NEAR(a.confidence, 0.95, 1e-9);
  EXPECT_THROW(WilsonInterval(3, 2), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(0, 0), std::invalid_argument);
}

TEST(Dispersion, BadSettingsAreRefusedWithTheReason) {
  const Problem problem = testing::PaperStandardProblem();
  std::string error;
  DispersionSpec spec;
  spec.speed_sd = -0.1;
  EXPECT_FALSE(IsValidForDispersion(problem, spec, &error));
  EXPECT_NE(error.find("speed_sd"), std::string::npos) << error;
  spec.speed_sd = std::nan("");
  EXPECT_FALSE(IsValidForDispersion(problem, spec, &error));
  spec = DispersionSpec{};
  spec.samples = 0;
  EXPECT_FALSE(IsValidForDispersion(problem, spec, &error));
  EXPECT_NE(error.find("samples"), std::string::npos) << error;
  spec.samples = kMaxDispersionSamples + 1;
  EXPECT_FALSE(IsValidForDispersion(problem, spec, &error));
  spec = DispersionSpec{};
  spec.catch_radius = 0.0;
  EXPECT_FALSE(IsValidForDispersion(problem, spec, &error));
  for (const double tolerance :
       {0.0, kMinIntegratorTolerance / 2, 2 * kMaxIntegratorTolerance, std::nan("")}) {
    spec = DispersionSpec{};
    spec.integrator_tolerance = tolerance;
    EXPECT_FALSE(IsValidForDispersion(problem, spec, &error)) << tolerance;
    EXPECT_NE(error.find("integrator_tolerance"), std::string::npos) << error;
  }
  spec = DispersionSpec{};
  spec.layover_sd = 0.01;  // the paper's throw gives attitude_zxz
  EXPECT_FALSE(IsValidForDispersion(problem, spec, &error));
  EXPECT_NE(error.find("attitude_zxz"), std::string::npos) << error;
  EXPECT_THROW(RunDispersion(problem, spec), std::invalid_argument);
  DispersionOptions options;
  options.num_threads = 0;
  EXPECT_THROW(RunDispersion(problem, DispersionSpec{}, options), std::invalid_argument);
}

// The robust cost is the mean of the nominal cost over the common samples: the stacked miss
// residuals scaled by 1/sqrt(K) give the mean squared miss of the K scattered flights.
TEST(RobustObjective, IsTheMeanOverTheCommonSamples) {
  const ProblemFile file = testing::ScatteredCalmProblem(5);
  const Problem& robust_problem = file.problem;
  const ThrowObjective robust(robust_problem, robust_problem.simulation, file.dispersion);
  EXPECT_EQ(robust.num_robust_samples(), 5);
  EXPECT_EQ(robust.num_residuals(), 5 * robust.residuals_per_sample());
  const std::vector<double> x = robust.FreeValues(ToThrowVector(robust_problem.throw_parameters));
  const ObjectiveEvaluation e = robust.Evaluate(x.data());

  Problem nominal_problem = robust_problem;
  nominal_problem.objective.robust = false;
  double sum = 0.0;
  for (int k = 0; k < 5; ++k) {
    const Problem p = ScatteredProblem(
        nominal_problem, DrawScatter(file.dispersion, RobustSampleSeed(file.dispersion.seed), k));
    const FlightResult flight = Simulate(p, ReturnPointOnly({}));
    sum += flight.return_point.miss_vector.squaredNorm();
  }
  // The same five flights both ways (the same throws, air, catch point and settings): only the
  // sums differ, the objective's of m_k / 5 against (sum m_k) / 5, a few ulp of the sum.
  EXPECT_NEAR(e.mean_squared_miss, sum / 5.0, 8.0 * std::numeric_limits<double>::epsilon() * sum);
}

// Levenberg-Marquardt from the nominal answer accepts only steps that lower the robust cost, so
// the robust throw's mean squared miss on the fit samples is at most the nominal one's. Its catch
// probability on the (independent, larger) evaluation samples is at least the nominal's within
// three standard errors of the paired difference.
TEST(RobustObjective, RobustThrowIsCaughtAtLeastAsOftenAsTheNominalThrow) {
  const ProblemFile file = testing::ScatteredCalmProblem(4);
  OptimizerOptions options = file.optimizer;
  options.max_local_iterations = 8;
  options.record_trajectory = false;
  const OptimizationSummary summary = Optimize(file.problem, options, file.dispersion);
  ASSERT_TRUE(summary.IsConverged()) << summary.message;
  ASSERT_TRUE(summary.robust.has_value());
  const RobustOptimum& r = *summary.robust;
  EXPECT_LE(r.robust_mean_squared_miss, r.nominal_mean_squared_miss);

  Problem nominal = summary.problem;
  Problem robust = summary.problem;
  robust.throw_parameters = r.robust_throw;
  DispersionOptions no_sensitivity;
  no_sensitivity.compute_sensitivity = false;
  const DispersionResult a = RunDispersion(nominal, file.dispersion, no_sensitivity);
  const DispersionResult b = RunDispersion(robust, file.dispersion, no_sensitivity);
  EXPECT_EQ(a.catch_probability.successes, r.nominal_catch_probability.successes);
  EXPECT_EQ(b.catch_probability.successes, r.robust_catch_probability.successes);
  double only_nominal = 0, only_robust = 0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    only_nominal += a.samples[k].caught && !b.samples[k].caught ? 1 : 0;
    only_robust += b.samples[k].caught && !a.samples[k].caught ? 1 : 0;
  }
  const double n = static_cast<double>(a.samples.size());
  const double difference = (only_robust - only_nominal) / n;
  const double se =
      std::sqrt((only_robust + only_nominal) / n - difference * difference) / std::sqrt(n);
  EXPECT_GE(difference, -3.0 * se)
      << "nominal " << a.catch_probability.estimate << ", robust " << b.catch_probability.estimate;
}

// A time limit that passes as the robust stage begins (the simulated clock jumps past it at the
// stage's first report): the robust throw is unfinished, so the optimization is no answer
// (exit 1 at the command line), and the comparison's figures over scattered throws never flown
// are unknown, never 0 (issue 27: it said "converged", "0 scattered throws: 0", caught 0.0 %).
TEST(RobustObjective, ARobustStageCutByTheTimeLimitIsNoAnswerAndItsUnflownFiguresAreUnknown) {
  const ProblemFile file = testing::ScatteredCalmProblem(4);
  testing::SimulatedClock clock;  // still, but for the jump
  OptimizerOptions options = file.optimizer;
  options.record_trajectory = false;
  options.max_time_s = 100.0;
  options.clock = &clock;
  bool jumped = false;
  options.progress = [&](const OptimizationProgress& p) {
    if (p.stage == OptimizerStage::kRobust && !jumped) {
      jumped = true;
      clock.Advance(2.0 * options.max_time_s);
    }
    return true;
  };
  const OptimizationSummary s = Optimize(file.problem, options, file.dispersion);
  ASSERT_TRUE(jumped) << "the robust stage never reported";
  ASSERT_TRUE(s.robust.has_value());
  EXPECT_EQ(s.termination_type, TerminationType::kNoConvergence) << s.message;
  EXPECT_NE(s.message.find("robust stage"), std::string::npos) << s.message;
  EXPECT_TRUE(s.robust->time_limit_reached);
  EXPECT_TRUE(s.robust->flight.WasStopped());
  EXPECT_EQ(s.robust->nominal_catch_probability.trials, 0);
  EXPECT_FALSE(s.robust->nominal_rms_miss.has_value());
  EXPECT_FALSE(s.robust->robust_rms_miss.has_value());
  const std::string text = cli::RobustComparisonText(s);
  EXPECT_NE(text.find("unknown"), std::string::npos) << text;
  EXPECT_EQ(text.find(" 0.0 %"), std::string::npos) << text;
  const nlohmann::ordered_json j = cli::RobustJson(s.problem, *s.robust);
  EXPECT_TRUE(j.at("rms_miss").at("nominal").is_null());
  EXPECT_TRUE(j.at("catch_probability").at("robust").is_null());
}

// paper_calm's returning throw (rounded) with a practised thrower's scatter, under which it is
// caught about 40 % of the time: samples on both sides of the catch circle.
ProblemFile ReturningThrowWithScatter(int robust_samples) {
  ProblemFile file = testing::LoadShippedProblemFile("paper_calm_dispersion.toml");
  file.problem.objective.robust = true;
  file.problem.objective.robust_samples = robust_samples;
  file.problem.objective.robust_measure = RobustMeasure::kCatchProbability;
  return file;
}

// The catch measure's residual for sample k is R sqrt(2 (1 - s_k) / K), s_k the logistic of
// (R^2 - |miss_k|^2) / (2 R w), w = R / 5, so that the cost is R^2 times the fraction not caught
// (smoothed); its misses are those of the squared-miss objective on the same common samples.
TEST(RobustObjective, CatchMeasureIsTheSmoothedFractionCaught) {
  constexpr int kSamples = 5;
  const ProblemFile file = ReturningThrowWithScatter(kSamples);
  const Problem& catch_problem = file.problem;
  Problem squared_miss_problem = catch_problem;
  squared_miss_problem.objective.robust_measure = RobustMeasure::kMeanSquaredMiss;
  const ThrowObjective catch_objective(catch_problem, catch_problem.simulation, file.dispersion);
  const ThrowObjective squared_miss(squared_miss_problem, catch_problem.simulation,
                                    file.dispersion);
  ASSERT_TRUE(catch_objective.catch_measure());
  EXPECT_EQ(catch_objective.residuals_per_sample(), squared_miss.residuals_per_sample() - 2);
  EXPECT_EQ(catch_objective.num_residuals(), kSamples * catch_objective.residuals_per_sample());
  const std::vector<double> x =
      catch_objective.FreeValues(ToThrowVector(catch_problem.throw_parameters));
  const ObjectiveEvaluation e = catch_objective.Evaluate(x.data());
  const ObjectiveEvaluation reference = squared_miss.Evaluate(x.data());
  // The same flights on the same samples, their misses summed alike (throw_objective.cc): equal
  // in fact; 1e-12 of it keeps a margin.
  EXPECT_NEAR(e.mean_squared_miss, reference.mean_squared_miss,
              1e-12 * reference.mean_squared_miss);

  const double R = file.dispersion.catch_radius;
  const double w = R / 5.0;
  const int per_sample = catch_objective.residuals_per_sample();
  double fraction = 0.0;
  int near_the_circle = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double* block = reference.residuals.data() + k * squared_miss.residuals_per_sample();
    // The squared-miss block is the miss vector over sqrt(K).
    const double miss_squared =
        kSamples * (block[0] * block[0] + block[1] * block[1] + block[2] * block[2]);
    const double s = 1.0 / (1.0 + std::exp(-(R * R - miss_squared) / (2.0 * R * w)));
    fraction += s / kSamples;
    EXPECT_NEAR(e.residuals[k * per_sample], R * std::sqrt(2.0 * (1.0 - s) / kSamples), 1e-12 * R)
        << "sample " << k;
    if (s > 0.05 && s < 0.95) ++near_the_circle;
  }
  ASSERT_GT(near_the_circle, 0) << "no sample near the circle: the smoothing would go untested";
  // Exact in exact arithmetic: the misses read back from the scaled residuals (K / sqrt(K)^2, a
  // few u) and the logistic written as 1 - 1/(1 + e^z) round to ~1e-15 (slope at most 1/4 in z,
  // z to a few u of (R^2 + |miss|^2) / (0.4 R^2)), which 1e-12 bounds.
  EXPECT_NEAR(e.smoothed_catch_probability, fraction, 1e-12);
  EXPECT_NEAR(reference.smoothed_catch_probability, fraction, 1e-12) << "whichever the measure";
  // Every constraint holds at paper_calm's answer, so the cost is the catch term alone.
  EXPECT_NEAR(e.cost, R * R * (1.0 - fraction), 1e-12 * R * R);
}

// The catch measure's derivatives (through the logistic and the root) against central
// differences, with the bound of jacobian_check.h.
TEST(RobustObjective, CatchMeasureJacobianMatchesCentralDifferences) {
  ProblemFile file = ReturningThrowWithScatter(5);
  Problem& p = file.problem;
  p.simulation.integrator_tolerance = 1e-12;
  const ThrowObjective objective(p, p.simulation, file.dispersion);
  const std::vector<double> x = objective.FreeValues(ToThrowVector(p.throw_parameters));
  // Only a sample near the circle has a catch residual whose derivative is not negligible.
  const ObjectiveEvaluation at_x = objective.Evaluate(x.data());
  ASSERT_GT(at_x.smoothed_catch_probability, 0.1);
  ASSERT_LT(at_x.smoothed_catch_probability, 0.9);
  const std::vector<double> jacobian = testing::CheckedJacobian(objective, x);
  const int n = objective.num_free();
  double largest = 0.0;  // over the catch residuals, the first of each sample's block
  for (int i = 0; i < objective.num_residuals(); i += objective.residuals_per_sample()) {
    for (int k = 0; k < n; ++k) largest = std::max(largest, std::abs(jacobian[i * n + k]));
  }
  EXPECT_GT(largest, 1e-3) << "the catch residuals should depend on the throw";
}

// The catch stage starts from the squared-miss answer, Levenberg-Marquardt accepts only steps that
// lower its cost, and the nominal throw is kept if it costs less: so on the catch objective the
// robust throw costs at most what the squared-miss answer and the nominal throw cost. The
// reported fractions are the catch objective's own evaluations.
TEST(RobustObjective, CatchMeasureThrowCostsAtMostTheSquaredMissAndNominalThrows) {
  ProblemFile file = testing::ScatteredCalmProblem(4);
  Problem& problem = file.problem;
  OptimizerOptions options = file.optimizer;
  options.max_local_iterations = 4;
  options.record_trajectory = false;
  const OptimizationSummary squared = Optimize(problem, options, file.dispersion);
  problem.objective.robust_measure = RobustMeasure::kCatchProbability;
  const OptimizationSummary summary = Optimize(problem, options, file.dispersion);
  ASSERT_TRUE(squared.robust.has_value() && summary.robust.has_value()) << summary.message;
  const RobustOptimum& r = *summary.robust;
  EXPECT_EQ(squared.robust->measure, RobustMeasure::kMeanSquaredMiss);
  EXPECT_EQ(r.measure, RobustMeasure::kCatchProbability);

  const ThrowObjective judge(problem, problem.simulation, file.dispersion);
  const auto judged = [&](const ThrowParameters& t) {
    const std::vector<double> x = judge.FreeValues(ToThrowVector(t));
    return judge.Evaluate(x.data());
  };
  const ObjectiveEvaluation at_nominal = judged(summary.best_throw);
  const ObjectiveEvaluation at_squared = judged(squared.robust->robust_throw);
  const ObjectiveEvaluation at_robust = judged(r.robust_throw);
  EXPECT_LE(at_robust.cost, at_squared.cost);
  EXPECT_LE(at_robust.cost, at_nominal.cost);
  // The same throws flown on the same samples with the same settings as the stage's own judges
  // (robust_stage.cc), so equal in fact; 1e-12 keeps a margin.
  EXPECT_NEAR(at_nominal.smoothed_catch_probability, r.nominal_smoothed_catch_probability, 1e-12);
  EXPECT_NEAR(at_robust.smoothed_catch_probability, r.robust_smoothed_catch_probability, 1e-12);
  EXPECT_NEAR(at_robust.mean_squared_miss, r.robust_mean_squared_miss,
              1e-12 * r.robust_mean_squared_miss);
}

// A flight that cannot be integrated keeps the failure penalty under the catch measure: capped
// like a far miss it would cost less than a flight that misses and breaks a constraint.
TEST(RobustObjective, CatchMeasureKeepsTheFailurePenalty) {
  ProblemFile file = ReturningThrowWithScatter(3);
  Problem& p = file.problem;
  p.simulation.max_steps = 5;  // no flight gets back within five steps
  const ThrowObjective objective(p, p.simulation, file.dispersion);
  const std::vector<double> x = objective.FreeValues(ToThrowVector(p.throw_parameters));
  const ObjectiveEvaluation e = objective.Evaluate(x.data());
  EXPECT_TRUE(e.failed);
  EXPECT_EQ(e.smoothed_catch_probability, 0.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(e.residuals[k * objective.residuals_per_sample()],
                     kFailurePenalty / std::sqrt(3.0));
  }
}

TEST(RobustObjective, NeedsScatter) {
  Problem problem = testing::LoadShippedProblem("paper_calm.toml");
  problem.objective.robust = true;
  std::string error;
  EXPECT_FALSE(IsValidForOptimization(problem, DispersionSpec{}, FamilyOptions{}, &error));
  EXPECT_NE(error.find("[dispersion]"), std::string::npos) << error;
}

}  // namespace
}  // namespace boomerang
