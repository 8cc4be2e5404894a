// The energy budget of a flight (flight_result.h's MechanicalEnergy): in still air the
// aerodynamic forces can only take energy away, so a rise beyond the integration error means the
// model creates energy, and an answer that relies on it would not fly. The paper model does so
// (docs/physics.md §9.15); the blade elements do not (tests/energy_test.cc).
#ifndef BOOMERANG_FLIGHT_ENERGY_CHECK_H_
#define BOOMERANG_FLIGHT_ENERGY_CHECK_H_

#include <string>

#include "boomerang/flight/flight_result.h"
#include "boomerang/model/problem.h"

namespace boomerang {

struct EnergyGain {
  bool still_air = false;  // no wind, no gust: the energy can only fall
  double rise = 0.0;       // max - initial [J]
  double allowed = 0.0;    // what the integration error may explain [J]
  bool detected = false;   // still_air && rise > allowed
};

// A rise of more than kAllowedEnergyRise of the initial energy: far above what the integrator's
// tolerance (1e-8 per step by default) leaves after a flight's few thousand steps, far below the
// tens of per cent a model that creates energy gains.
inline constexpr double kAllowedEnergyRise = 1e-3;

EnergyGain AssessEnergyGain(const Problem& problem, const FlightResult& flight);

// "" or one sentence naming the model and the rise, for the words, the JSON and the report.
std::string EnergyWarning(const Problem& problem, const FlightResult& flight);

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_ENERGY_CHECK_H_
