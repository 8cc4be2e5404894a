#include "cli/flight_summary_text.h"

#include <fmt/format.h>

#include "boomerang/planform.h"
#include "boomerang/units.h"

namespace boomerang::cli {

std::string FlightSummaryText(const Problem& problem, const FlightResult& flight) {
  const Planform planform(problem.boomerang);
  const ThrowParameters& t = problem.throw_parameters;
  std::string s;
  s += fmt::format(
      "{}: {}{} boomerang of {:.0f} g, thrown at {:.1f} m/s, {:.1f} deg above the "
      "horizon, azimuth {:.1f} deg, spinning at {:.1f} rev/s, from {:.2f} m.\n",
      problem.name.empty() ? "flight" : problem.name,
      problem.boomerang.handedness == Handedness::kLeft ? "left-handed " : "",
      PlanformWords(problem.boomerang.planform), planform.mass() * 1e3, t.speed,
      RadiansToDegrees(t.elevation), RadiansToDegrees(t.azimuth),
      RadPerSecondToRevPerSecond(t.spin_rate), t.release_height);
  s += fmt::format("It went out {:.1f} m, climbed to {:.1f} m and {}.\n", flight.outbound_range,
                   flight.max_height, flight.message);
  if (flight.max_range > flight.outbound_range + 0.05) {
    s += fmt::format("After coming back it flew on, as far as {:.1f} m from the thrower.\n",
                     flight.max_range);
  }
  const ReturnPoint& rp = flight.return_point;
  switch (rp.kind) {
    case ReturnKind::kClosestApproach:
      s += fmt::format(
          "On the way back it passed {:.2f} m from the catch point at {:.2f} s, "
          "moving at {:.1f} m/s.\n",
          rp.miss_distance, rp.time, rp.ground_speed);
      break;
    case ReturnKind::kLandedFirst:
      s += fmt::format("It did not come back past the catch point: it landed {:.2f} m from it.\n",
                       rp.miss_distance);
      break;
    case ReturnKind::kEndedFirst:
      s += fmt::format(
          "It did not come back before the run ended; it was then {:.2f} m from the "
          "catch point.\n",
          rp.miss_distance);
      break;
  }
  if (flight.landing_point) {
    s += fmt::format("Landing point: X {:.2f} m, Y {:.2f} m.\n", (*flight.landing_point)(0),
                     (*flight.landing_point)(1));
  }
  return s;
}

}  // namespace boomerang::cli
