// A flight summary as JSON, shared by `simulate --json` and `optimize --json`.
#ifndef BOOMERANG_CLI_FLIGHT_JSON_H_
#define BOOMERANG_CLI_FLIGHT_JSON_H_

#include <nlohmann/json.hpp>
#include <vector>

#include "boomerang/flight/flight_result.h"
#include "boomerang/model/problem.h"
#include "boomerang/search/optimization_summary.h"

namespace boomerang::cli {

// mass, cg_offset, inertia (3x3), flight_time, max_height, max_range, outbound_range,
// end_reason, message, return {kind, time, point, miss_vector, miss_distance, speed, airspeed},
// landing_point (null if it did not land), energy {initial_j, final_j, max_j, max_time_s,
// warning ("" or why the model created energy)}, catch_point, steps. SI units throughout.
nlohmann::ordered_json FlightSummaryJson(const Problem& problem, const FlightResult& flight);

// The throw with the same keys and units as the [throw] section of a problem file.
nlohmann::ordered_json ThrowJson(const ThrowParameters& throw_parameters);

// [{parameter (its [throw] key), bound ("lower" or "upper")}] for the free parameters on a bound.
nlohmann::ordered_json BoundContactsJson(const std::vector<BoundContact>& contacts);

// `optimize --json`: throw, at_bounds, miss_distance, converged, flight (as simulate --json),
// constraint_violations, termination {type, message, global, local}, evaluations {global,
// local}, history, wall_time_s, time_limit_reached.
nlohmann::ordered_json OptimizationJson(const OptimizationSummary& summary);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_FLIGHT_JSON_H_
