// The members of a traced family as CSV, one row per member in the summary's order (curve by
// curve, along each).
#ifndef BOOMERANG_FAMILY_FAMILY_CSV_H_
#define BOOMERANG_FAMILY_FAMILY_CSV_H_

#include <ostream>

#include "boomerang/family/family_summary.h"

namespace boomerang {

// Columns: member, curve, arclength (box units, signed from the start's point), the throw
// (release_height_m, speed_m_per_s, elevation_deg, azimuth_deg, layover_deg, spin_rev_per_s,
// spin_phase_deg, pitch_deg), direction_from_wind_deg (DegreesToTheThrowersSideOfTheWind: to the
// right for a right-handed boomerang; empty in calm air), outbound_range_m, max_height_m,
// return_time_s, flight_time_s, catch_speed_m_per_s, miss_m, energy_initial_j, energy_final_j,
// energy_max_j (these nine empty for a member whose own flight a time limit or Ctrl-C cut short),
// catch_probability, catch_probability_lower, catch_probability_upper, catch_samples (empty
// without scatter, or when none of the member's scattered throws was flown), linearized_miss_m (nan
// when the time limit cut its flights short, family_summary.h), then for every free parameter
// horizontal_miss_per_<its [throw] key> (m per unit of that key: horizontal_miss_per_azimuth_deg
// in m per deg, horizontal_miss_per_speed in m per m/s), and smallest_singular_value (m per box
// unit). 17 significant digits.
void WriteFamilyCsv(const ReturnFamilySummary& family, std::ostream& out);

}  // namespace boomerang

#endif  // BOOMERANG_FAMILY_FAMILY_CSV_H_
