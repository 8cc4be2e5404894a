// A flight in plain words for the thrower: how far out, how high, how long, how close it came.
#ifndef BOOMERANG_CLI_FLIGHT_SUMMARY_TEXT_H_
#define BOOMERANG_CLI_FLIGHT_SUMMARY_TEXT_H_

#include <string>

#include "boomerang/flight/flight_result.h"
#include "boomerang/model/problem.h"

namespace boomerang::cli {

std::string FlightSummaryText(const Problem& problem, const FlightResult& flight);

// "Energy: 48.7 J at release, 14.1 J at the end." and, when the model created energy in still
// air (energy_check.h), a "Warning: ..." line.
std::string EnergyLine(const Problem& problem, const FlightResult& flight);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_FLIGHT_SUMMARY_TEXT_H_
