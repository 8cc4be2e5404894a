#include "cli/throw_advice_text.h"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/core/units.h"
#include "boomerang/flight/energy_check.h"

namespace boomerang::cli {

double DegreesLeftOfTheWind(double azimuth, double wind_from) {
  double d = std::remainder(RadiansToDegrees(azimuth - wind_from), 360.0);
  if (d <= -180.0) d += 360.0;
  return d;
}

namespace {

// "14.9 deg to the left of the wind", or `ahead` ("into the wind", "along the X axis") when the
// angle rounds to 0.0 in the one decimal shown.
std::string Side(double degrees_left, std::string_view reference, std::string_view ahead) {
  if (std::abs(degrees_left) < 0.05) return std::string(ahead);
  return fmt::format("{:.1f} deg to the {} of {}", std::abs(degrees_left),
                     degrees_left > 0 ? "left" : "right", reference);
}

}  // namespace

namespace {

// " (at its lower bound of [optimize.bounds])" for a parameter the search was held at.
std::string BoundNote(const std::vector<BoundContact>& contacts, ThrowParameter parameter) {
  for (const BoundContact& c : contacts) {
    if (c.parameter == parameter) {
      return fmt::format(" (at its {} bound in [optimize.bounds])", c.upper ? "upper" : "lower");
    }
  }
  return "";
}

// The throw, a line per parameter, each free one on a bound marked so.
std::string ThrowLines(const Problem& p, const ThrowParameters& t) {
  const std::vector<BoundContact> at = BoundContacts(p.optimization, t);
  std::string text;
  if (p.environment.wind_speed > 0.0) {
    const double left = DegreesLeftOfTheWind(t.azimuth, p.environment.wind_from);
    text += fmt::format(
        "  direction  {} ({:.1f} m/s from azimuth {:.1f} deg); "
        "azimuth {:.1f} deg{}\n",
        Side(left, "the wind", "into the wind"), p.environment.wind_speed,
        RadiansToDegrees(p.environment.wind_from), RadiansToDegrees(t.azimuth),
        BoundNote(at, ThrowParameter::kAzimuth));
  } else {
    text += fmt::format(
        "  direction  {} (calm air: any direction works the same; "
        "azimuth {:.1f} deg)\n",
        Side(RadiansToDegrees(t.azimuth), "the X axis", "along the X axis"),
        RadiansToDegrees(t.azimuth));
  }
  if (t.attitude_zxz) {
    text +=
        fmt::format("  attitude   ZXZ (beta, i, theta) = ({:.1f}, {:.1f}, {:.1f}) deg\n",
                    RadiansToDegrees((*t.attitude_zxz)(0)), RadiansToDegrees((*t.attitude_zxz)(1)),
                    RadiansToDegrees((*t.attitude_zxz)(2)));
  } else {
    text += fmt::format("  layover    {:.1f} deg from vertical (0 = vertical, 90 = flat){}\n",
                        RadiansToDegrees(t.layover), BoundNote(at, ThrowParameter::kLayover));
    if (t.pitch != 0.0 || !BoundNote(at, ThrowParameter::kPitch).empty()) {
      text += fmt::format("  pitch      {:.1f} deg nose up{}\n", RadiansToDegrees(t.pitch),
                          BoundNote(at, ThrowParameter::kPitch));
    }
  }
  text += fmt::format("  elevation  {:.1f} deg above the horizon{}\n",
                      RadiansToDegrees(t.elevation), BoundNote(at, ThrowParameter::kElevation));
  text +=
      fmt::format("  speed      {:.1f} m/s{}\n", t.speed, BoundNote(at, ThrowParameter::kSpeed));
  text += fmt::format("  spin       {:.1f} rev/s{}\n", RadPerSecondToRevPerSecond(t.spin_rate),
                      BoundNote(at, ThrowParameter::kSpinRate));
  text += fmt::format("  release    {:.2f} m above the ground{}\n", t.release_height,
                      BoundNote(at, ThrowParameter::kReleaseHeight));
  return text;
}

std::string FlightLine(const FlightResult& f) {
  const ReturnPoint& r = f.return_point;
  std::string text = fmt::format("out {:.1f} m, up to {:.1f} m, ", f.outbound_range, f.max_height);
  switch (r.kind) {
    case ReturnKind::kClosestApproach:
      text += fmt::format("back after {:.2f} s, {:.3g} m from the catch point, at {:.1f} m/s.\n",
                          r.time, r.miss_distance, r.ground_speed);
      break;
    case ReturnKind::kLandedFirst:
      text += fmt::format("lands after {:.2f} s, {:.3g} m from the catch point.\n", r.time,
                          r.miss_distance);
      break;
    case ReturnKind::kEndedFirst:
      text += fmt::format("not back after {:.2f} s ({}).\n", r.time, f.Message());
      break;
  }
  return text;
}

}  // namespace

std::string ThrowAdviceText(const OptimizationSummary& s) {
  const Problem& p = s.problem;
  const std::string name = p.name.empty() ? "problem" : p.name;
  std::string text;
  if (s.robust) {
    // objective.robust asked for the most forgiving throw: it is the answer, and the throw that
    // returns exactly (the nominal one) is the comparison beside it (RobustComparisonText).
    const RobustOptimum& r = *s.robust;
    text += fmt::format(
        "{}: {} (the most forgiving throw, objective.robust)\n", name,
        s.IsConverged() ? "throw it like this" : "no returning throw found; the best attempt was");
    text += ThrowLines(p, r.robust_throw);
    text += "Predicted flight, thrown exactly: " + FlightLine(r.flight);
    if (const std::string w = EnergyWarning(p, r.flight); !w.empty()) {
      text += "Warning: " + w + ".\n";
    }
    if (!r.constraint_violations.empty()) {
      text += fmt::format("Thrown exactly it breaks a constraint: {}.\n", r.constraint_violations);
    }
    text += fmt::format(
        "The throw that returns when thrown exactly (the nominal answer, {:.3g} m from the catch "
        "point) is compared with it below.\n",
        s.miss_distance);
  } else {
    text += fmt::format(
        "{}: {}\n", name,
        s.IsConverged() ? "throw it like this" : "no returning throw found; the best attempt was");
    text += ThrowLines(p, s.best_throw);
    text += "Predicted flight: " + FlightLine(s.flight);
    if (const std::string w = EnergyWarning(p, s.flight); !w.empty()) {
      text += "Warning: " + w + ".\n";
    }
  }
  if (!s.IsConverged()) text += fmt::format("Why: {}.\n", s.message);
  text += fmt::format("Search: {} in {:.2f} s ({} global + {} local evaluations).\n",
                      ToString(s.termination_type), s.wall_time_s, s.global_evaluations,
                      s.local_evaluations);
  if (s.time_limit_reached) text += fmt::format("Note: {}.\n", s.TimeLimitNote());
  if (const std::string note = s.ThreadsNote(); !note.empty()) {
    text += fmt::format("Note: {}.\n", note);
  }
  if (!BoundContacts(p.optimization, s.robust ? s.robust->robust_throw : s.best_throw).empty()) {
    text +=
        "Note: a parameter marked above sits on its bound: the search was held there, and a "
        "wider range in [optimize.bounds] may give another answer.\n";
  }
  return text;
}

}  // namespace boomerang::cli
