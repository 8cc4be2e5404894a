#include "cli/flight_summary_text.h"

#include <fmt/format.h>

#include <string>

#include "boomerang/body/planform.h"
#include "boomerang/core/units.h"
#include "boomerang/flight/energy_check.h"

namespace boomerang::cli {

std::string EnergyLine(const Problem& problem, const FlightResult& flight) {
  const MechanicalEnergy& e = flight.energy;
  std::string s =
      fmt::format("Energy: {:.3g} J at release, {:.3g} J at the end", e.initial, e.final);
  if (e.max > e.initial) s += fmt::format(", at most {:.3g} J at {:.2f} s", e.max, e.max_time);
  s += ".\n";
  if (const std::string warning = EnergyWarning(problem, flight); !warning.empty()) {
    s += "Warning: " + warning + ".\n";
  }
  return s;
}

std::string FlightSummaryText(const Problem& problem, const FlightResult& flight) {
  const Planform planform(problem.boomerang);
  const ThrowParameters& t = problem.throw_parameters;
  std::string s;
  // How it was thrown: the attitude is given either by the layover (and pitch) or in full.
  std::string attitude;
  if (t.attitude_zxz) {
    attitude = fmt::format(
        "attitude ZXZ ({:.1f}, {:.1f}, {:.1f}) deg", RadiansToDegrees((*t.attitude_zxz)(0)),
        RadiansToDegrees((*t.attitude_zxz)(1)), RadiansToDegrees((*t.attitude_zxz)(2)));
  } else {
    attitude = fmt::format("layover {:.1f} deg", RadiansToDegrees(t.layover));
    if (t.pitch != 0.0) attitude += fmt::format(", pitch {:.1f} deg", RadiansToDegrees(t.pitch));
  }
  s += fmt::format(
      "{}: {}{} boomerang of {:.0f} g, thrown at {:.1f} m/s, {:.1f} deg above the "
      "horizon, azimuth {:.1f} deg, {}, spinning at {:.1f} rev/s, from {:.2f} m.\n",
      problem.name.empty() ? "flight" : problem.name,
      problem.boomerang.handedness == Handedness::kLeft ? "left-handed " : "",
      PlanformWords(problem.boomerang.planform), planform.mass() * 1e3, t.speed,
      RadiansToDegrees(t.elevation), RadiansToDegrees(t.azimuth), attitude,
      RadPerSecondToRevPerSecond(t.spin_rate), t.release_height);
  // The flight in the order it happened: out, back (or not), away again, the end.
  s += fmt::format("It went out {:.1f} m and climbed to {:.1f} m.\n", flight.outbound_range,
                   flight.max_height);
  const ReturnPoint& rp = flight.return_point;
  switch (rp.kind) {
    case ReturnKind::kClosestApproach:
      s += fmt::format(
          "On the way back it passed {:.2f} m from the catch point at {:.2f} s, "
          "moving at {:.1f} m/s.\n",
          rp.miss_distance, rp.time, rp.ground_speed);
      if (flight.max_range > flight.outbound_range + 0.05) {
        s += fmt::format("Then it flew away again, as far as {:.1f} m from the thrower.\n",
                         flight.max_range);
      }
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
  // The messages of a physical end read as a verb phrase ("landed after 1.68 s", "still flying
  // at the time limit of 20.00 s"); the others are reasons the integration could not go on.
  if (!flight.IsPhysical()) {
    s += "The simulation stopped: " + flight.Message() + ".\n";
  } else if (flight.end_reason == FlightEndReason::kReachedMaxTime) {
    s += "It was " + flight.Message() + ".\n";
  } else {
    s += "It " + flight.Message() + ".\n";
  }
  if (flight.landing_point) {
    s += fmt::format("Landing point: X {:.2f} m, Y {:.2f} m.\n", (*flight.landing_point)(0),
                     (*flight.landing_point)(1));
  }
  s += EnergyLine(problem, flight);
  return s;
}

}  // namespace boomerang::cli
