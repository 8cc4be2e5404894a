// The simulator's entry points for double precision: a problem in, a flight out.
#ifndef BOOMERANG_FLIGHT_SIMULATION_H_
#define BOOMERANG_FLIGHT_SIMULATION_H_

#include <string>

#include "boomerang/flight/flight_result.h"
#include "boomerang/flight/flight_run_options.h"
#include "boomerang/model/problem.h"

namespace boomerang {

// Why a problem cannot be simulated (non-finite or out-of-domain values, a shape that is not a
// boomerang, integrator settings that cannot run). The problem-file reader checks the files'
// stricter ranges; this is the library's own precondition.
bool IsValid(const Problem& problem, std::string* error);

// Flies problem.throw_parameters. Precondition: IsValid(problem); throws std::invalid_argument
// with the reason otherwise. Every flight that starts ends with a FlightEndReason: a throw that
// does not come back, hits the ground at once or cannot be integrated is a result, not an error.
FlightResult Simulate(const Problem& problem, const FlightRunOptions& run_options = {});

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_SIMULATION_H_
