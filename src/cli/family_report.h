// The family of returns for people and programs: `boomerang family`'s table in words, its JSON
// and its picture's data; and, for `optimize` with objective.prefer, how the answer was chosen.
#ifndef BOOMERANG_CLI_FAMILY_REPORT_H_
#define BOOMERANG_CLI_FAMILY_REPORT_H_

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "boomerang/family/family_summary.h"
#include "boomerang/search/optimization_summary.h"
#include "plot/family_figure.h"

namespace boomerang::cli {

// The members that a named choice picks, with a one-letter mark for the table: F first_found,
// M most_forgiving, G gentlest_catch, T typical_throw.
struct FamilyPick {
  FamilyPreference preference = FamilyPreference::kFirstFound;
  char mark = 'F';
  int member = -1;
};
std::vector<FamilyPick> FamilyPicks(const ReturnFamilySummary& family);

// The table, one row per member (docs/output.md "family"), then the curves' ends, the turning
// and branch points, where the throwers' 30-70 deg from the wind lies, what each objective.prefer
// picks, and what it cost.
std::string FamilyText(const ReturnFamilySummary& family);

// {problem, free_parameters, traced_parameters, termination {type, message}, start_member,
// members [{curve, arclength, throw (as ThrowJson), direction_from_wind_deg (null in calm air),
// flight {outbound_range, max_height, return_time, flight_time, catch_speed, miss_distance,
// return_kind, energy {initial_j, final_j, max_j}}, forgiveness {linearized_miss,
// catch_probability (null or {estimate, lower, upper, confidence, caught, samples}), rms_miss,
// sensitivity [{parameter, unit, miss_per_unit [x, y, z], horizontal_miss_per_unit}]},
// smallest_singular_value, typical_throw_distance}], curves [{traced, held {key: value in file
// units}, first_member, members, ends [{kind, description, parameter, bound, constraint}] x 2}],
// turning_points [{curve, after_member, parameter, extreme, value}], branch_points [{curve,
// after_member, throw, smallest_singular_value}], preferred {first_found, most_forgiving,
// gentlest_catch, typical_throw}, notes, evaluations {flights, jacobian_flights, member_flights,
// sensitivity_flights}, wall_time_s, time_limit_reached}. SI units except where a key names its
// unit (file units).
nlohmann::ordered_json FamilyJson(const ReturnFamilySummary& family);

// The picture's data: the first traced axis (the direction from the wind when the azimuth is
// free in wind) against the other two, coloured by the catch probability (with scatter) or the
// linearised miss, the throwers' band in wind, and the ground tracks of `tracks` (label, flight
// with samples).
plot::FamilyFigure FamilyFigureOf(const ReturnFamilySummary& family,
                                  const std::vector<std::pair<std::string, FlightResult>>& tracks);

// `optimize` with objective.prefer: a line saying which member was chosen from how many and why
// ("" without a choice).
std::string FamilyChoiceText(const OptimizationSummary& summary);
// {prefer, members, changed, first_found (as ThrowJson), first_found_figure, chosen_figure,
// termination {type, message}, flights, wall_time_s}
nlohmann::ordered_json FamilyChoiceJson(const FamilyChoice& choice);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_FAMILY_REPORT_H_
