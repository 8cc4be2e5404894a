#include "boomerang/family/family_csv.h"

#include <fmt/format.h>

#include <string>

#include "boomerang/core/units.h"
#include "boomerang/family/family_choice.h"
#include "boomerang/model/throw_state.h"

namespace boomerang {
void WriteFamilyCsv(const ReturnFamilySummary& family, std::ostream& out) {
  out << "member,curve,arclength,release_height_m,speed_m_per_s,elevation_deg,azimuth_deg,"
         "layover_deg,spin_rev_per_s,spin_phase_deg,pitch_deg,direction_from_wind_deg,"
         "outbound_range_m,max_height_m,return_time_s,flight_time_s,catch_speed_m_per_s,miss_m,"
         "energy_initial_j,energy_final_j,energy_max_j,catch_probability,"
         "catch_probability_lower,catch_probability_upper,catch_samples,linearized_miss_m";
  for (ThrowParameter p : family.free_parameters)
    out << ",horizontal_miss_per_" << ThrowParameterKey(p);
  out << ",smallest_singular_value\n";
  const bool wind = family.problem.environment.wind_speed > 0.0;
  for (size_t k = 0; k < family.members.size(); ++k) {
    const ReturnFamilyMember& m = family.members[k];
    const ThrowParameters& t = m.throw_parameters;
    const FlightResult& f = m.flight;
    std::string row = fmt::format(
        "{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},", k,
        m.curve, m.arclength, t.release_height, t.speed, RadiansToDegrees(t.elevation),
        RadiansToDegrees(t.azimuth), RadiansToDegrees(t.layover),
        RadPerSecondToRevPerSecond(t.spin_rate), RadiansToDegrees(t.spin_phase),
        RadiansToDegrees(t.pitch));
    if (wind) {
      row += fmt::format("{:.17g}", DegreesToTheThrowersSideOfTheWind(family.problem, t.azimuth));
    }
    if (f.WasStopped()) {
      row += ",,,,,,,,,,";  // cut by a time limit or Ctrl-C: none of its figures is the throw's
    } else {
      row +=
          fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},",
                      f.outbound_range, f.max_height, f.return_point.time, f.flight_time,
                      f.return_point.ground_speed, f.return_point.miss_distance, f.energy.initial,
                      f.energy.final, f.energy.max);
    }
    if (const auto& p = m.forgiveness.catch_probability) {
      row += fmt::format("{:.17g},{:.17g},{:.17g},{}", p->estimate, p->lower, p->upper, p->trials);
    } else {
      row += ",,,";
    }
    row += fmt::format(",{:.17g}", m.forgiveness.linearized_miss);
    for (const MissSensitivity& s : m.forgiveness.sensitivities) {
      row += fmt::format(",{:.17g}", s.horizontal_miss_per_unit);
    }
    row += fmt::format(",{:.17g}\n", m.smallest_singular_value);
    out << row;
  }
}

}  // namespace boomerang
