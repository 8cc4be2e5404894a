// The recorded trajectory as CSV: one row per sample, SI units and degrees named in the header.
#ifndef BOOMERANG_IO_TRAJECTORY_CSV_H_
#define BOOMERANG_IO_TRAJECTORY_CSV_H_

#include <ostream>

#include "boomerang/flight/flight_result.h"

namespace boomerang {

// Columns: t_s, x_m, y_m, z_m, vx_mps, vy_mps, vz_mps, q_eps1, q_eps2, q_eps3, q_eta,
// omega1_radps, omega2_radps, omega3_radps, inflow_mps, inflow_fore_aft_mps, inflow_lateral_mps,
// beta_deg, inclination_deg, theta_deg, energy_j.
// Positions and velocities are of G in the inertial frame; the quaternion is R_bi's (Hughes);
// the body rates are in the body frame; the inflow states are those of induced_inflow.h (zero
// unless aerodynamics.inflow = "dynamic"); the angles are R_bi's ZXZ Euler angles; the energy
// is the mechanical energy (flight_result.h).
void WriteTrajectoryCsv(const FlightResult& flight, std::ostream& out);

}  // namespace boomerang

#endif  // BOOMERANG_IO_TRAJECTORY_CSV_H_
