// Every Monte Carlo sample of a dispersion as CSV: the throw as thrown and what became of it.
#ifndef BOOMERANG_DISPERSION_DISPERSION_CSV_H_
#define BOOMERANG_DISPERSION_DISPERSION_CSV_H_

#include <ostream>

#include "boomerang/dispersion/dispersion.h"

namespace boomerang {

// One row per sample in index order. Columns: sample, release_height_m, speed_m_per_s,
// elevation_deg, azimuth_deg, layover_deg, pitch_deg, spin_rev_per_s, air_x_m_per_s,
// air_y_m_per_s, air_z_m_per_s (wind plus gust, inertial), end_reason, return_kind,
// return_time_s, return_x_m, return_y_m, return_z_m, miss_m, caught (0 or 1). Layover and
// pitch are unused (and do not scatter) when the problem gives attitude_zxz_deg.
void WriteDispersionCsv(const DispersionResult& result, std::ostream& out);

}  // namespace boomerang

#endif  // BOOMERANG_DISPERSION_DISPERSION_CSV_H_
