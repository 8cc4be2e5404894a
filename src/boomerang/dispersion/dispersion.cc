#include "boomerang/dispersion/dispersion.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "boomerang/core/parallel_for.h"
#include "boomerang/core/units.h"
#include "boomerang/flight/return_point_shift.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/model/search_box_rules.h"
#include "boomerang/model/state.h"

namespace boomerang {
namespace {}  // namespace

bool DispersionOptions::IsValid(std::string* error) const {
  if (num_threads < 1 || num_threads > 256) {
    if (error != nullptr) *error = fmt::format("threads = {} must be in [1, 256]", num_threads);
    return false;
  }
  return true;
}

ErrorEllipse ErrorEllipseFor(const Eigen::Matrix2d& s, const Eigen::Vector2d& center,
                             double sigma_multiple) {
  // Eigenvalues of [[a, b], [b, c]]: (a + c)/2 +- sqrt(((a - c)/2)^2 + b^2); the major axis is at
  // atan2(2b, a - c) / 2.
  const double a = s(0, 0), b = 0.5 * (s(0, 1) + s(1, 0)), c = s(1, 1);
  const double mean = 0.5 * (a + c);
  const double radius = std::hypot(0.5 * (a - c), b);
  ErrorEllipse e;
  e.sigma_multiple = sigma_multiple;
  e.gaussian_probability = 1.0 - std::exp(-0.5 * sigma_multiple * sigma_multiple);
  e.center = center;
  // Rounding can make a zero eigenvalue slightly negative.
  e.semi_major = sigma_multiple * std::sqrt(std::max(0.0, mean + radius));
  e.semi_minor = sigma_multiple * std::sqrt(std::max(0.0, mean - radius));
  e.orientation = 0.5 * std::atan2(2.0 * b, a - c);
  if (e.orientation <= -0.5 * kPi) e.orientation += kPi;
  return e;
}

ProportionEstimate WilsonInterval(long successes, long trials, double z) {
  if (trials <= 0 || successes < 0 || successes > trials || !(z > 0.0) || !std::isfinite(z)) {
    throw std::invalid_argument(
        fmt::format("WilsonInterval: need 0 <= successes ({}) <= trials ({}), trials > 0 and z > 0",
                    successes, trials));
  }
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double center = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  ProportionEstimate e;
  e.successes = successes;
  e.trials = trials;
  e.estimate = p;
  e.lower = std::max(0.0, center - half);
  e.upper = std::min(1.0, center + half);
  e.z = z;
  e.confidence = std::erf(z / std::sqrt(2.0));
  return e;
}

std::vector<Eigen::Vector2d> DispersionResult::HorizontalReturnPoints() const {
  std::vector<Eigen::Vector2d> points;
  points.reserve(samples.size());
  for (const DispersionSampleOutcome& s : samples) {
    if (s.physical) points.push_back(s.return_point.position.head<2>());
  }
  return points;
}

bool IsValidForDispersion(const Problem& problem, const DispersionSpec& spec, std::string* error) {
  if (!IsValid(problem, error)) return false;
  if (!spec.IsValid(error)) return false;
  if (const auto v = internal::CheckScatterWithAttitude(problem, spec)) {
    if (error != nullptr) *error = v->message;
    return false;
  }
  return true;
}

double DispersionIntegratorTolerance(const Problem& problem, const DispersionSpec& spec) {
  return spec.integrator_tolerance.value_or(HasPulsingLoads(problem.aerodynamics.model)
                                                ? DispersionSpec::kBladeElementIntegratorTolerance
                                                : DispersionSpec::kSmoothLoadsIntegratorTolerance);
}

DispersionResult RunDispersion(const Problem& nominal_problem, const DispersionSpec& spec,
                               const DispersionOptions& options) {
  const Clock& clock = options.clock != nullptr ? *options.clock : SteadyClock();
  const double start_s = clock.Seconds();
  std::string error;
  if (!IsValidForDispersion(nominal_problem, spec, &error) || !options.IsValid(&error)) {
    throw std::invalid_argument("RunDispersion: " + error);
  }
  // Every flight of the run, the nominal included, at the dispersion's own tolerance: the
  // statistics need their sampling error, not micrometres (DispersionSpec::integrator_tolerance),
  // and the nominal is then flown as the samples are, so that zero scatter gives back the
  // nominal return to the bit.
  Problem problem = nominal_problem;
  problem.simulation.integrator_tolerance = DispersionIntegratorTolerance(nominal_problem, spec);
  // simulation.max_wall_time bounds the whole run: every sample shares one deadline (each
  // Simulate below would otherwise give its own flight the whole limit).
  DispersionOptions run_options = options;
  if (problem.simulation.max_wall_time) {
    const double own = start_s + *problem.simulation.max_wall_time;
    if (run_options.stop.clock == nullptr || own < run_options.stop.deadline_s) {
      run_options.stop.clock = &clock;
      run_options.stop.deadline_s = own;
    }
  }
  DispersionResult r;
  r.spec = spec;
  r.nominal_throw = problem.throw_parameters;
  r.catch_point = problem.CatchPoint();
  r.num_threads = options.num_threads;
  r.integrator_tolerance = problem.simulation.integrator_tolerance;
  r.nominal_return = Simulate(problem, ReturnPointOnly(run_options.stop)).return_point;

  r.samples.resize(static_cast<std::size_t>(spec.samples));
  std::mutex progress_mutex;
  long flown_so_far = 0;
  std::atomic<int> stop_reason{static_cast<int>(StopReason::kNone)};
  const int refused = internal::RunParallel(spec.samples, options.num_threads, [&](int k) {
    DispersionSampleOutcome& s = r.samples[static_cast<std::size_t>(k)];
    s.index = k;
    // Once stopped, the remaining samples are skipped without asking again.
    if (stop_reason.load() != static_cast<int>(StopReason::kNone)) return;
    if (const StopReason why = run_options.stop.Check(); why != StopReason::kNone) {
      stop_reason.store(static_cast<int>(why));
      return;
    }
    const Problem p = ScatteredProblem(problem, DrawScatter(spec, spec.seed, k));
    const FlightResult flight = Simulate(p, ReturnPointOnly(run_options.stop));
    s.throw_parameters = p.throw_parameters;
    s.air_velocity_inertial = p.environment.WindVelocityInertial();
    s.end_reason = flight.end_reason;
    if (flight.WasStopped()) {  // not an outcome of the throw: not flown
      stop_reason.store(static_cast<int>(flight.end_reason == FlightEndReason::kInterrupted
                                             ? StopReason::kInterrupt
                                             : StopReason::kDeadline));
      return;
    }
    s.flown = true;
    s.return_point = flight.return_point;
    s.physical = flight.IsPhysical();
    s.caught = s.physical && flight.return_point.kind == ReturnKind::kClosestApproach &&
               flight.return_point.miss_distance <= spec.catch_radius;
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(++flown_so_far, spec.samples);
    }
  });
  r.stopped_by = static_cast<StopReason>(stop_reason.load());
  // The threads that ran: fewer than asked only when the system refused some.
  r.threads_refused = refused;
  if (refused > 0) r.num_threads = std::min(spec.samples, options.num_threads) - refused;

  // The statistics in index order, so that they are the same bits for any thread count.
  long caught = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double squared_miss = 0.0;
  for (const DispersionSampleOutcome& s : r.samples) {
    if (!s.flown) continue;
    ++r.flown_samples;
    caught += s.caught ? 1 : 0;
    if (!s.physical) {
      ++r.failed_samples;
      continue;
    }
    ++r.used_samples;
    r.landed_first += s.return_point.kind == ReturnKind::kLandedFirst ? 1 : 0;
    sum += s.return_point.position;
    squared_miss += s.return_point.miss_vector.squaredNorm();
  }
  if (r.used_samples > 0) {
    const double n = static_cast<double>(r.used_samples);
    r.mean_return_point = sum / n;
    r.rms_miss = std::sqrt(squared_miss / n);
    if (r.used_samples > 1) {
      // Two passes: the deviations from the mean, not the raw second moment, so that a tight
      // cluster far from the origin loses no digits.
      Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
      for (const DispersionSampleOutcome& s : r.samples) {
        if (!s.flown || !s.physical) continue;
        const Eigen::Vector3d d = s.return_point.position - r.mean_return_point;
        scatter += d * d.transpose();
      }
      r.return_point_covariance = scatter / (n - 1.0);
    }
  }
  for (int n = 1; n <= 3; ++n) {
    r.horizontal_ellipses[n - 1] =
        ErrorEllipseFor(r.return_point_covariance.topLeftCorner<2, 2>(),
                        r.mean_return_point.head<2>(), static_cast<double>(n));
  }
  if (r.flown_samples > 0) r.catch_probability = WilsonInterval(caught, r.flown_samples);

  if (options.compute_sensitivity && r.stopped_by == StopReason::kNone) {
    std::vector<ScatterSensitivity> sensitivities;
    for (int i = 0; i < kScatterSourceCount; ++i) {
      const auto source = static_cast<ScatterSource>(i);
      const double sd = StandardDeviation(spec, source);
      if (!(sd > 0.0)) continue;
      ScatterSensitivity s;
      s.source = source;
      s.standard_deviation = sd;
      sensitivities.push_back(s);
    }
    // A few flights: the samples' loop above has reported any refused thread.
    static_cast<void>(internal::RunParallel(
        static_cast<int>(sensitivities.size()), options.num_threads, [&](int j) {
          ScatterSensitivity& s = sensitivities[static_cast<std::size_t>(j)];
          ScatterDraw plus, minus;
          plus[s.source] = s.standard_deviation;
          minus[s.source] = -s.standard_deviation;
          const ReturnPointShift shift = FlyReturnPointShift(
              ScatteredProblem(problem, plus), ScatteredProblem(problem, minus), run_options.stop);
          // A landing point against a closest approach still counts: the statistics above take a
          // landing point for the return point of a throw that lands first.
          s.measured = shift.physical;
          s.shift_per_sigma =
              s.measured ? Eigen::Vector3d(0.5 * shift.shift) : Eigen::Vector3d::Zero();
          s.horizontal_variance = s.shift_per_sigma.head<2>().squaredNorm();
        }));
    double total = 0.0;
    for (const ScatterSensitivity& s : sensitivities) {
      total += s.horizontal_variance;
      r.linearized_covariance += s.shift_per_sigma * s.shift_per_sigma.transpose();
    }
    for (ScatterSensitivity& s : sensitivities) {
      s.share = total > 0.0 ? s.horizontal_variance / total : 0.0;
    }
    std::stable_sort(sensitivities.begin(), sensitivities.end(),
                     [](const ScatterSensitivity& a, const ScatterSensitivity& b) {
                       return a.horizontal_variance > b.horizontal_variance;
                     });
    r.sensitivities = std::move(sensitivities);
    // A limit that passed during these flights cut some of them: their differences mean nothing.
    if (const StopReason why = run_options.stop.Check(); why != StopReason::kNone) {
      r.stopped_by = why;
      r.sensitivities.clear();
      r.linearized_covariance.setZero();
    }
  }
  r.wall_time_s = clock.Seconds() - start_s;
  return r;
}

}  // namespace boomerang
