// A dispersion's summary for people (words) and for programs (JSON), and the robust optimum's
// side-by-side comparison that `optimize` prints with objective.robust.
#ifndef BOOMERANG_CLI_DISPERSION_REPORT_H_
#define BOOMERANG_CLI_DISPERSION_REPORT_H_

#include <nlohmann/json.hpp>
#include <string>

#include "boomerang/dispersion/dispersion.h"
#include "boomerang/search/optimization_summary.h"

namespace boomerang::cli {

std::string DispersionText(const Problem& problem, const DispersionResult& result);

// throw (the nominal one, as ThrowJson), nominal_return {point, miss_distance, kind}, samples
// {total, flown, used, failed, landed_first}, stopped_early ("none", "time_limit",
// "interrupted"), seed, integrator_tolerance (every flight's), catch_point, catch_radius,
// mean_return_point, covariance (3x3), rms_miss, ellipses [{sigma, gaussian_probability, center,
// semi_major, semi_minor, orientation_deg}], catch_probability {estimate, lower, upper, confidence,
// caught, samples}, sensitivity [{source, standard_deviation, shift_per_sigma,
// horizontal_variance, share, measured}], threads, wall_time_s. SI units; angles in degrees where
// the key says so.
nlohmann::ordered_json DispersionJson(const DispersionResult& result);

// Nominal and robust throw side by side (a few lines), for `optimize` with objective.robust.
std::string RobustComparisonText(const OptimizationSummary& summary);
// {throw, at_bounds, miss_distance, constraint_violations, flight (as FlightSummaryJson),
//  measure, common_samples, mean_squared_miss {nominal, robust}, smoothed_catch_probability
//  {nominal, robust}, catch_probability {nominal, robust}, rms_miss {nominal, robust},
//  evaluations, termination, time_limit_reached}
nlohmann::ordered_json RobustJson(const Problem& problem, const RobustOptimum& robust);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_DISPERSION_REPORT_H_
