#include "cli/dispersion_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "boomerang/core/units.h"
#include "cli/flight_json.h"

namespace boomerang::cli {
namespace {

nlohmann::ordered_json Vector(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

// A standard deviation in the units of the file key that sets it.
std::pair<double, std::string_view> InFileUnits(ScatterSource source, double sd) {
  switch (source) {
    case ScatterSource::kReleaseHeight:
      return {sd, "m"};
    case ScatterSource::kElevation:
    case ScatterSource::kAzimuth:
    case ScatterSource::kLayover:
    case ScatterSource::kPitch:
    case ScatterSource::kWindDirection:
      return {RadiansToDegrees(sd), "deg"};
    case ScatterSource::kSpinRate:
      return {RadPerSecondToRevPerSecond(sd), "rev/s"};
    default:
      return {sd, "m/s"};
  }
}

std::string Percent(double p) { return fmt::format("{:.1f} %", 100.0 * p); }

std::string ReturnInWords(const ReturnPoint& r) {
  switch (r.kind) {
    case ReturnKind::kClosestApproach:
      return fmt::format("back after {:.2f} s, {:.3g} m from the catch point", r.time,
                         r.miss_distance);
    case ReturnKind::kLandedFirst:
      return fmt::format("lands after {:.2f} s, {:.3g} m from the catch point", r.time,
                         r.miss_distance);
    case ReturnKind::kEndedFirst:
      break;
  }
  return fmt::format("not back after {:.2f} s", r.time);
}

// null when nothing was tried: an unknown proportion, not 0.
nlohmann::ordered_json ProportionJson(const ProportionEstimate& p) {
  if (p.trials == 0) return nullptr;
  return {{"estimate", p.estimate},     {"lower", p.lower},      {"upper", p.upper},
          {"confidence", p.confidence}, {"caught", p.successes}, {"samples", p.trials}};
}

}  // namespace

std::string DispersionText(const Problem& problem, const DispersionResult& r) {
  const DispersionSpec& spec = r.spec;
  std::string text;
  text += fmt::format(
      "{}: {} throws scattered around the nominal one (seed {}, integrator tolerance {:g}, {} "
      "thread{}{}, {:.2f} s)\n",
      problem.name.empty() ? "problem" : problem.name, spec.samples, spec.seed,
      r.integrator_tolerance, r.num_threads, r.num_threads == 1 ? "" : "s",
      r.threads_refused > 0
          ? fmt::format(" ({} more would not start: a memory or process limit; the results are "
                        "the same)",
                        r.threads_refused)
          : "",
      r.wall_time_s);
  text += fmt::format("Thrown exactly: {}.\n", ReturnInWords(r.nominal_return));
  if (r.stopped_by != StopReason::kNone) {
    text += fmt::format(
        "Stopped early ({}): {} of the {} throws were flown; every figure below is over those "
        "alone{}.\n",
        r.stopped_by == StopReason::kInterrupt ? "interrupted"
                                               : "the wall-clock limit simulation.max_wall_time_s "
                                                 "passed",
        r.flown_samples, spec.samples,
        r.flown_samples < spec.samples ? ", and which ones they are depends on the machine" : "");
  }
  if (r.flown_samples > 0 && !r.HasReturnStatistics()) {
    const auto failed = std::find_if(r.samples.begin(), r.samples.end(),
                                     [](const DispersionSampleOutcome& o) { return o.flown; });
    text += fmt::format(
        "No answer: none of the {} flights could be flown to its end (the first ended: {}); "
        "what they would tell is unknown.\n",
        r.flown_samples, ToString(failed->end_reason));
  }
  text += fmt::format("Return points ({} of {} flights used", r.used_samples, r.flown_samples);
  if (r.failed_samples > 0) text += fmt::format(", {} could not be integrated", r.failed_samples);
  if (r.landed_first > 0) {
    text +=
        fmt::format("; {} landed before coming back: their landing point counts", r.landed_first);
  }
  text += "):\n";
  const Eigen::Vector3d& m = r.mean_return_point;
  const Eigen::Matrix3d& c = r.return_point_covariance;
  if (r.HasReturnStatistics()) {
    text += fmt::format(
        "  mean       ({:.3f}, {:.3f}, {:.3f}) m; catch point ({:.3f}, {:.3f}, "
        "{:.3f}) m; RMS miss {:.3g} m\n",
        m.x(), m.y(), m.z(), r.catch_point.x(), r.catch_point.y(), r.catch_point.z(), r.rms_miss);
  } else {
    text += fmt::format(
        "  mean       unknown: no flight could be used; catch point ({:.3f}, {:.3f}, {:.3f}) m; "
        "RMS miss unknown\n",
        r.catch_point.x(), r.catch_point.y(), r.catch_point.z());
  }
  if (r.HasSpreadStatistics()) {
    const double sx = std::sqrt(c(0, 0)), sy = std::sqrt(c(1, 1)), sz = std::sqrt(c(2, 2));
    text +=
        fmt::format("  std dev    x {:.3g} m, y {:.3g} m, z {:.3g} m; correlation(x, y) {:.2f}\n",
                    sx, sy, sz, sx > 0.0 && sy > 0.0 ? c(0, 1) / (sx * sy) : 0.0);
    text +=
        "  ellipses   horizontal, about the mean; a 2-D Gaussian puts 39.3 / 86.5 / 98.9 % "
        "inside\n";
    for (const ErrorEllipse& e : r.horizontal_ellipses) {
      text += fmt::format(
          "    {:.0f} sigma  semi-axes {:.3g} x {:.3g} m, major axis {:.1f} deg from X towards "
          "Y\n",
          e.sigma_multiple, e.semi_major, e.semi_minor, RadiansToDegrees(e.orientation));
    }
  } else {
    text += "  std dev    unknown: a spread needs at least two used flights; no ellipses\n";
  }
  const ProportionEstimate& p = r.catch_probability;
  if (r.HasCatchStatistics()) {
    text +=
        fmt::format("Caught within {:.2f} m: {} of {} = {} ({:.0f} % Wilson interval {} to {})\n",
                    spec.catch_radius, p.successes, p.trials, Percent(p.estimate),
                    100.0 * p.confidence, Percent(p.lower), Percent(p.upper));
  } else {
    text +=
        fmt::format("Caught within {:.2f} m: unknown (no throw was flown)\n", spec.catch_radius);
  }
  if (!r.sensitivities.empty()) {
    text +=
        "What matters most (horizontal shift of the return point per standard deviation, "
        "and its share of the linearised variance):\n";
    for (const ScatterSensitivity& s : r.sensitivities) {
      const auto [sd, unit] = InFileUnits(s.source, s.standard_deviation);
      if (!s.measured) {
        text += fmt::format("  {:<15} sd {:>7.3g} {:<6} not measured: a flight at +-1 sd failed\n",
                            ToString(s.source), sd, unit);
        continue;
      }
      text += fmt::format("  {:<15} sd {:>7.3g} {:<6} {:>8.3g} m  {:>6}\n", ToString(s.source), sd,
                          unit, std::sqrt(s.horizontal_variance), Percent(s.share));
    }
  } else if (!spec.HasScatter()) {
    text += "No scatter: every [dispersion] standard deviation is 0.\n";
  }
  return text;
}

nlohmann::ordered_json DispersionJson(const DispersionResult& r) {
  nlohmann::ordered_json j;
  j["throw"] = ThrowJson(r.nominal_throw);
  j["nominal_return"] = {{"kind", std::string(ToString(r.nominal_return.kind))},
                         {"point", Vector(r.nominal_return.position)},
                         {"miss_distance", r.nominal_return.miss_distance}};
  j["samples"] = {{"total", r.spec.samples},
                  {"flown", r.flown_samples},
                  {"used", r.used_samples},
                  {"failed", r.failed_samples},
                  {"landed_first", r.landed_first}};
  j["stopped_early"] = std::string(ToString(r.stopped_by));
  j["seed"] = r.spec.seed;
  j["integrator_tolerance"] = r.integrator_tolerance;
  j["catch_point"] = Vector(r.catch_point);
  j["catch_radius"] = r.spec.catch_radius;
  // Unknown figures are null (DispersionResult::HasReturnStatistics and HasSpreadStatistics).
  j["mean_return_point"] =
      r.HasReturnStatistics() ? Vector(r.mean_return_point) : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json covariance = nullptr;
  nlohmann::ordered_json ellipses = nullptr;
  if (r.HasSpreadStatistics()) {
    covariance = nlohmann::ordered_json::array();
    for (int i = 0; i < 3; ++i) {
      covariance.push_back({r.return_point_covariance(i, 0), r.return_point_covariance(i, 1),
                            r.return_point_covariance(i, 2)});
    }
    ellipses = nlohmann::ordered_json::array();
    for (const ErrorEllipse& e : r.horizontal_ellipses) {
      ellipses.push_back({{"sigma", e.sigma_multiple},
                          {"gaussian_probability", e.gaussian_probability},
                          {"center", {e.center.x(), e.center.y()}},
                          {"semi_major", e.semi_major},
                          {"semi_minor", e.semi_minor},
                          {"orientation_deg", RadiansToDegrees(e.orientation)}});
    }
  }
  j["covariance"] = covariance;
  j["rms_miss"] = r.HasReturnStatistics() ? nlohmann::ordered_json(r.rms_miss)
                                          : nlohmann::ordered_json(nullptr);
  j["ellipses"] = ellipses;
  j["catch_probability"] = ProportionJson(r.catch_probability);
  nlohmann::ordered_json sensitivity = nlohmann::ordered_json::array();
  for (const ScatterSensitivity& s : r.sensitivities) {
    sensitivity.push_back({{"source", std::string(ToString(s.source))},
                           {"standard_deviation", s.standard_deviation},
                           {"shift_per_sigma", Vector(s.shift_per_sigma)},
                           {"horizontal_variance", s.horizontal_variance},
                           {"share", s.share},
                           {"measured", s.measured}});
  }
  j["sensitivity"] = sensitivity;
  j["threads"] = r.num_threads;
  j["threads_refused"] = r.threads_refused;
  j["wall_time_s"] = r.wall_time_s;
  return j;
}

std::string RobustComparisonText(const OptimizationSummary& s) {
  if (!s.robust) return "";
  const RobustOptimum& r = *s.robust;
  const ThrowParameters& n = s.best_throw;
  const ThrowParameters& b = r.robust_throw;
  std::string text =
      fmt::format("Robust throw (objective.robust, robust_measure = {}) beside the nominal one:\n",
                  ToString(r.measure));
  text += fmt::format("  {:<40} {:>12} {:>12}\n", "", "nominal", "robust");
  const auto row = [&](std::string_view name, double a, double c, std::string_view format) {
    text += fmt::format("  {:<40} {:>12} {:>12}\n", name, fmt::format(fmt::runtime(format), a),
                        fmt::format(fmt::runtime(format), c));
  };
  row("speed [m/s]", n.speed, b.speed, "{:.2f}");
  row("elevation [deg]", RadiansToDegrees(n.elevation), RadiansToDegrees(b.elevation), "{:.2f}");
  row("azimuth [deg]", RadiansToDegrees(n.azimuth), RadiansToDegrees(b.azimuth), "{:.2f}");
  if (!n.attitude_zxz) {
    row("layover [deg]", RadiansToDegrees(n.layover), RadiansToDegrees(b.layover), "{:.2f}");
    row("pitch [deg]", RadiansToDegrees(n.pitch), RadiansToDegrees(b.pitch), "{:.2f}");
  }
  row("spin [rev/s]", RadPerSecondToRevPerSecond(n.spin_rate),
      RadPerSecondToRevPerSecond(b.spin_rate), "{:.2f}");
  row("release height [m]", n.release_height, b.release_height, "{:.2f}");
  row("miss thrown exactly [m]", s.miss_distance, r.miss_distance, "{:.3g}");
  row(fmt::format("mean squared miss, {} fit samples [m^2]", r.common_samples),
      r.nominal_mean_squared_miss, r.robust_mean_squared_miss, "{:.3g}");
  row(fmt::format("smoothed caught, {} fit samples", r.common_samples),
      100.0 * r.nominal_smoothed_catch_probability, 100.0 * r.robust_smoothed_catch_probability,
      "{:.1f} %");
  const ProportionEstimate& pn = r.nominal_catch_probability;
  const ProportionEstimate& pr = r.robust_catch_probability;
  // A figure the time limit or an interrupt left without samples is unknown, not 0.
  const auto cell = [](const std::optional<double>& v, double scale, std::string_view format) {
    return v ? fmt::format(fmt::runtime(format), scale * *v) : std::string("unknown");
  };
  const auto rate = [](const ProportionEstimate& p) {
    return p.trials > 0 ? std::optional<double>(p.estimate) : std::nullopt;
  };
  const auto interval = [](const ProportionEstimate& p) {
    return p.trials > 0 ? fmt::format("{:.1f}-{:.1f} %", 100.0 * p.lower, 100.0 * p.upper)
                        : std::string("unknown");
  };
  const std::string scattered = pn.trials == pr.trials
                                    ? fmt::format("{}", pn.trials)
                                    : fmt::format("{} / {}", pn.trials, pr.trials);
  text += fmt::format(
      "  {:<40} {:>12} {:>12}\n", fmt::format("RMS miss, {} scattered throws [m]", scattered),
      cell(r.nominal_rms_miss, 1.0, "{:.3g}"), cell(r.robust_rms_miss, 1.0, "{:.3g}"));
  text +=
      fmt::format("  {:<40} {:>12} {:>12}\n", fmt::format("caught within {:.2f} m", r.catch_radius),
                  cell(rate(pn), 100.0, "{:.1f} %"), cell(rate(pr), 100.0, "{:.1f} %"));
  text += fmt::format(
      "  {:<40} {:>12} {:>12}\n",
      fmt::format("  {:.0f} % Wilson interval", 100.0 * std::erf(kZ95 / std::sqrt(2.0))),
      interval(pn), interval(pr));
  text += fmt::format("Robust stage: {} evaluations; {}\n", r.evaluations, r.termination);
  return text;
}

nlohmann::ordered_json RobustJson(const Problem& problem, const RobustOptimum& r) {
  nlohmann::ordered_json j;
  j["throw"] = ThrowJson(r.robust_throw);
  j["at_bounds"] = BoundContactsJson(BoundContacts(problem.optimization, r.robust_throw));
  j["miss_distance"] = r.miss_distance;
  j["constraint_violations"] = r.constraint_violations;
  j["flight"] = FlightSummaryJson(problem, r.flight);
  j["measure"] = ToString(r.measure);
  j["common_samples"] = r.common_samples;
  j["mean_squared_miss"] = {{"nominal", r.nominal_mean_squared_miss},
                            {"robust", r.robust_mean_squared_miss}};
  j["smoothed_catch_probability"] = {{"nominal", r.nominal_smoothed_catch_probability},
                                     {"robust", r.robust_smoothed_catch_probability}};
  j["catch_probability"] = {{"nominal", ProportionJson(r.nominal_catch_probability)},
                            {"robust", ProportionJson(r.robust_catch_probability)}};
  const auto known = [](const std::optional<double>& v) {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
  };
  j["rms_miss"] = {{"nominal", known(r.nominal_rms_miss)}, {"robust", known(r.robust_rms_miss)}};
  j["evaluations"] = r.evaluations;
  j["termination"] = r.termination;
  j["time_limit_reached"] = r.time_limit_reached;
  return j;
}

}  // namespace boomerang::cli
