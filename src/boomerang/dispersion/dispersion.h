// Monte Carlo dispersion (docs/dispersion.md): how forgiving a throw is. Throws scattered around
// the nominal one (DispersionSpec, DispersionSampler) are flown on several threads, and the
// scatter of their return points is summarised: mean and covariance, horizontal 1/2/3-sigma
// ellipses, the probability of a catch with its Wilson interval, and which source of scatter
// matters most. Every figure is bit-identical for any number of threads.
#ifndef BOOMERANG_DISPERSION_DISPERSION_H_
#define BOOMERANG_DISPERSION_DISPERSION_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "boomerang/core/stop_condition.h"
#include "boomerang/dispersion/dispersion_sampler.h"
#include "boomerang/flight/flight_result.h"
#include "boomerang/model/problem.h"
#include "boomerang/options/dispersion_spec.h"

namespace boomerang {

struct DispersionOptions {
  int num_threads = 2;  // The results do not depend on it.
  // Two extra flights per scattering source for the sensitivity ranking.
  bool compute_sensitivity = true;
  // A time limit or an interrupt: once it says stop, the samples in flight are cut and no more
  // are started; the statistics are then over the samples flown (DispersionResult::stopped_by).
  // Which samples those are depends on the machine and num_threads.
  StopCondition stop;
  // wall_time_s is measured on it (not owned; nullptr: SteadyClock()).
  const Clock* clock = nullptr;
  // Called (never concurrently) after each sample with the samples flown so far and
  // spec.samples; may be empty.
  std::function<void(long flown, long total)> progress;

  bool IsValid(std::string* error) const;  // 1 <= num_threads <= 256
};

// One Monte Carlo throw and what became of it.
struct DispersionSampleOutcome {
  std::int64_t index = 0;            // k: its draws depend only on (seed, k)
  ThrowParameters throw_parameters;  // as thrown (SI units, radians)
  Eigen::Vector3d air_velocity_inertial = Eigen::Vector3d::Zero();  // wind + gust [m/s]
  FlightEndReason end_reason = FlightEndReason::kStoppedAtReturn;
  ReturnPoint return_point;  // model.md §8, relative to the nominal catch point
  bool flown = false;        // false: DispersionOptions::stop ended the run before it was flown
  bool physical = false;     // FlightResult::IsPhysical(): used in the statistics
  bool caught = false;       // came back (closest approach) within the catch radius
};

// The n-sigma error ellipse of a 2-D Gaussian with the sample covariance: the points x with
// (x - c)^T S^-1 (x - c) = n^2. For a Gaussian it contains the fraction 1 - exp(-n^2 / 2) of the
// returns: 39.3 % (1 sigma), 86.5 % (2 sigma), 98.9 % (3 sigma) -- not the 68/95/99.7 % of one
// dimension.
struct ErrorEllipse {
  double sigma_multiple = 1.0;                       // n
  double gaussian_probability = 0.0;                 // 1 - exp(-n^2 / 2)
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // mean return point (X, Y) [m]
  double semi_major = 0.0;                           // n sqrt(largest eigenvalue) [m]
  double semi_minor = 0.0;                           // n sqrt(smallest eigenvalue) [m]
  double orientation = 0.0;  // the major axis from X towards Y [rad], in (-pi/2, pi/2]
};
// Closed-form eigen-decomposition of a symmetric positive semi-definite 2x2 covariance.
ErrorEllipse ErrorEllipseFor(const Eigen::Matrix2d& covariance, const Eigen::Vector2d& center,
                             double sigma_multiple);

// A binomial proportion with its Wilson score interval (Wilson 1927), which stays inside [0, 1]
// and keeps its coverage for proportions near 0 or 1, where the normal approximation fails.
struct ProportionEstimate {
  long successes = 0;
  long trials = 0;
  double estimate = 0.0;  // successes / trials
  double lower = 0.0;
  double upper = 1.0;
  double z = 0.0;           // the standard normal quantile the interval was made with
  double confidence = 0.0;  // its two-sided confidence, erf(z / sqrt 2)
};
inline constexpr double kZ95 = 1.959963984540054;  // the 97.5 % normal quantile: 95 % intervals
// Precondition: 0 <= successes <= trials, trials > 0, z > 0; throws std::invalid_argument.
ProportionEstimate WilsonInterval(long successes, long trials, double z = kZ95);

// How much one source of scatter moves the return point, linearised by a central difference at
// +-1 standard deviation around the nominal throw.
struct ScatterSensitivity {
  ScatterSource source = ScatterSource::kSpeed;
  double standard_deviation = 0.0;  // SI units and radians
  // J_i sigma_i: (P(+sigma) - P(-sigma)) / 2 [m], the return point's shift per sigma.
  Eigen::Vector3d shift_per_sigma = Eigen::Vector3d::Zero();
  double horizontal_variance = 0.0;  // |shift_per_sigma in X, Y|^2 [m^2]
  double share = 0.0;                // of the sum of horizontal_variance over the sources
  // False when one of the two flights was cut short by the numerics (FlightResult::IsPhysical;
  // e.g. a release moved below the ground): no return point to take a difference of, so the
  // shift, the variance and the share are 0 and the source is left out of J Sigma J^T.
  bool measured = true;
};

struct DispersionResult {
  ThrowParameters nominal_throw;
  ReturnPoint nominal_return;  // the exact throw's
  Eigen::Vector3d catch_point = Eigen::Vector3d::Zero();
  DispersionSpec spec;
  // What every flight flew at, the nominal's too: DispersionIntegratorTolerance(problem, spec),
  // which depends on the model when spec leaves it unset.
  double integrator_tolerance = 0.0;

  std::vector<DispersionSampleOutcome> samples;  // in index order, spec.samples of them
  long flown_samples = 0;                        // all of them unless stopped_by says why not
  long used_samples = 0;                         // physical flights, which enter the statistics
  long failed_samples = 0;  // flown but cut short by the numerics (and never caught)
  long landed_first = 0;    // physical, but landed before coming back
  // kNone, or what ended the run early (a time limit, an interrupt): the figures below are then
  // over the flown samples only, and the sensitivities are not computed.
  StopReason stopped_by = StopReason::kNone;

  // Over the used samples (a landing point stands in for the return point of a throw that
  // lands first, model.md §8). Covariance with the 1/(n - 1) normalisation. Placeholders (zero)
  // where the samples do not give them: see HasReturnStatistics and HasSpreadStatistics.
  Eigen::Vector3d mean_return_point = Eigen::Vector3d::Zero();
  Eigen::Matrix3d return_point_covariance = Eigen::Matrix3d::Zero();
  double rms_miss = 0.0;                              // sqrt(mean |P - C|^2) [m]
  std::array<ErrorEllipse, 3> horizontal_ellipses{};  // 1, 2, 3 sigma
  ProportionEstimate catch_probability;               // over the flown samples (trials = 0:
                                                      // none flown, unknown)

  // Sources with a positive standard deviation, the largest horizontal_variance first (empty
  // without compute_sensitivity), and their sum J Sigma J^T.
  std::vector<ScatterSensitivity> sensitivities;
  Eigen::Matrix3d linearized_covariance = Eigen::Matrix3d::Zero();

  // The threads the samples were flown on: DispersionOptions::num_threads, or, when the system
  // would not start threads_refused of them (a memory or process limit), those that started
  // (no more than the samples), with the same results.
  int num_threads = 1;
  int threads_refused = 0;
  double wall_time_s = 0.0;

  // What the samples can tell: the mean and the RMS miss need one used sample, the covariance
  // and the ellipses two, the catch probability one flown sample. Without them those figures
  // are unknown (the fields hold zero placeholders), and reports say so, never "0".
  bool HasReturnStatistics() const { return used_samples > 0; }
  bool HasSpreadStatistics() const { return used_samples > 1; }
  bool HasCatchStatistics() const { return catch_probability.trials > 0; }

  // (X, Y) of every used sample's return point, in index order (for plots).
  std::vector<Eigen::Vector2d> HorizontalReturnPoints() const;
};

// Why a problem cannot be dispersed: IsValid(problem) fails, the spec is not valid, or layover
// or pitch scatter while the attitude is given by attitude_zxz (they would have no effect).
bool IsValidForDispersion(const Problem& problem, const DispersionSpec& spec, std::string* error);

// The integrator tolerance of every flight of a dispersion of problem: spec's, or unset, the
// default for problem's aerodynamic model (DispersionSpec::integrator_tolerance).
double DispersionIntegratorTolerance(const Problem& problem, const DispersionSpec& spec);

// Flies spec.samples throws of problem's [throw] scattered by spec, each to its return point,
// every flight (the nominal's too) at DispersionIntegratorTolerance(problem, spec) instead of
// problem.simulation.integrator_tolerance. Preconditions:
// IsValidForDispersion and options.IsValid(); throws std::invalid_argument otherwise.
DispersionResult RunDispersion(const Problem& problem, const DispersionSpec& spec,
                               const DispersionOptions& options = {});

}  // namespace boomerang

#endif  // BOOMERANG_DISPERSION_DISPERSION_H_
