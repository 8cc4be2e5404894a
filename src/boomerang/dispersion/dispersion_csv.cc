#include "boomerang/dispersion/dispersion_csv.h"

#include <fmt/format.h>

#include "boomerang/core/units.h"

namespace boomerang {

void WriteDispersionCsv(const DispersionResult& result, std::ostream& out) {
  out << "sample,release_height_m,speed_m_per_s,elevation_deg,azimuth_deg,layover_deg,pitch_deg,"
         "spin_rev_per_s,air_x_m_per_s,air_y_m_per_s,air_z_m_per_s,end_reason,return_kind,"
         "return_time_s,return_x_m,return_y_m,return_z_m,miss_m,caught\n";
  for (const DispersionSampleOutcome& s : result.samples) {
    if (!s.flown) continue;  // a run stopped early: only what was flown
    const ThrowParameters& t = s.throw_parameters;
    const ReturnPoint& r = s.return_point;
    // 17 significant digits: a CSV read back gives the same doubles.
    out << fmt::format(
        "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{},"
        "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n",
        s.index, t.release_height, t.speed, RadiansToDegrees(t.elevation),
        RadiansToDegrees(t.azimuth), RadiansToDegrees(t.layover), RadiansToDegrees(t.pitch),
        RadPerSecondToRevPerSecond(t.spin_rate), s.air_velocity_inertial.x(),
        s.air_velocity_inertial.y(), s.air_velocity_inertial.z(), ToString(s.end_reason),
        ToString(r.kind), r.time, r.position.x(), r.position.y(), r.position.z(), r.miss_distance,
        s.caught ? 1 : 0);
  }
}

}  // namespace boomerang
