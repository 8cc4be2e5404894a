#include "cli/throw_advice_text.h"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <string_view>

#include "boomerang/units.h"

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

std::string ThrowAdviceText(const OptimizationSummary& s) {
  const Problem& p = s.problem;
  const ThrowParameters& t = s.best_throw;
  std::string text;
  text += fmt::format("{}: {}\n", p.name.empty() ? "problem" : p.name,
                      s.IsSolutionUsable() ? "throw it like this"
                                           : "no returning throw found; the best attempt was");
  if (p.environment.wind_speed > 0.0) {
    const double left = DegreesLeftOfTheWind(t.azimuth, p.environment.wind_from);
    text += fmt::format(
        "  direction  {} ({:.1f} m/s from azimuth {:.1f} deg); "
        "azimuth {:.1f} deg\n",
        Side(left, "the wind", "into the wind"), p.environment.wind_speed,
        RadiansToDegrees(p.environment.wind_from), RadiansToDegrees(t.azimuth));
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
    text += fmt::format("  layover    {:.1f} deg from vertical (0 = vertical, 90 = flat)\n",
                        RadiansToDegrees(t.layover));
    if (t.pitch != 0.0)
      text += fmt::format("  pitch      {:.1f} deg nose up\n", RadiansToDegrees(t.pitch));
  }
  text += fmt::format("  elevation  {:.1f} deg above the horizon\n", RadiansToDegrees(t.elevation));
  text += fmt::format("  speed      {:.1f} m/s\n", t.speed);
  text += fmt::format("  spin       {:.1f} rev/s\n", RadPerSecondToRevPerSecond(t.spin_rate));
  text += fmt::format("  release    {:.2f} m above the ground\n", t.release_height);
  const FlightResult& f = s.flight;
  const ReturnPoint& r = f.return_point;
  text += fmt::format("Predicted flight: out {:.1f} m, up to {:.1f} m, ", f.outbound_range,
                      f.max_height);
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
      text += fmt::format("not back after {:.2f} s ({}).\n", r.time, f.message);
      break;
  }
  if (!s.IsSolutionUsable()) text += fmt::format("Why: {}.\n", s.message);
  text += fmt::format("Search: {} in {:.2f} s ({} global + {} local evaluations).\n",
                      ToString(s.termination_type), s.wall_time_s, s.global_evaluations,
                      s.local_evaluations);
  if (s.time_limit_reached) text += fmt::format("Note: {}.\n", s.TimeLimitNote());
  return text;
}

}  // namespace boomerang::cli
