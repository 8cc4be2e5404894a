#include "boomerang/flight/energy_check.h"

#include <fmt/format.h>

#include <cmath>

namespace boomerang {
namespace {

std::string_view ModelWords(AerodynamicModel model) {
  switch (model) {
    case AerodynamicModel::kPaper:
      return "the paper model (aerodynamics.model = \"paper\")";
    case AerodynamicModel::kBladeElement:
      return "the blade-element model";
    case AerodynamicModel::kAveraged:
      return "the averaged blade-element model";
  }
  return "the model";
}

}  // namespace

EnergyGain AssessEnergyGain(const Problem& problem, const FlightResult& flight) {
  EnergyGain gain;
  const Environment& e = problem.environment;
  gain.still_air = e.wind_speed == 0.0 && e.gust_inertial.isZero(0.0);
  gain.rise = flight.energy.max - flight.energy.initial;
  gain.allowed = kAllowedEnergyRise * std::abs(flight.energy.initial);
  gain.detected = gain.still_air && gain.rise > gain.allowed;
  return gain;
}

std::string EnergyWarning(const Problem& problem, const FlightResult& flight) {
  const EnergyGain gain = AssessEnergyGain(problem, flight);
  if (!gain.detected) return "";
  const MechanicalEnergy& m = flight.energy;
  const double percent = 100.0 * gain.rise / std::abs(m.initial);
  const std::string rise =
      percent >= 10.0 ? fmt::format("{:.0f}", percent) : fmt::format("{:.2g}", percent);
  return fmt::format(
      "in still air the boomerang's mechanical energy rose from {:.4g} J to {:.4g} J (+{} %, "
      "at t = {:.2f} s): {} creates energy, which no real boomerang can gain from still air, so "
      "a flight or a throw that relies on it would not happen (docs/physics.md §9.15)",
      m.initial, m.max, rise, m.max_time, ModelWords(problem.aerodynamics.model));
}

}  // namespace boomerang
