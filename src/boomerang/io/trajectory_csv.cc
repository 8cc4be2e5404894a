#include "boomerang/io/trajectory_csv.h"

#include <fmt/format.h>

#include "boomerang/core/units.h"
#include "boomerang/model/attitude.h"

namespace boomerang {

void WriteTrajectoryCsv(const FlightResult& flight, std::ostream& out) {
  out << "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,q_eps1,q_eps2,q_eps3,q_eta,"
         "omega1_radps,omega2_radps,omega3_radps,inflow_mps,inflow_fore_aft_mps,inflow_lateral_mps,"
         "beta_deg,"
         "inclination_deg,theta_deg,energy_j\n";
  for (const FlightSample& s : flight.samples) {
    const Quaternion4<double> q = s.state.segment<4>(6);
    const Eigen::Vector3d zxz = ZxzFromRotation<double>(RotationBodyFromInertial<double>(q));
    // 17 significant digits: a CSV read back gives the same doubles.
    std::string line = fmt::format("{:.17g}", s.time);
    for (int i = 0; i < kStateSize; ++i) line += fmt::format(",{:.17g}", s.state(i));
    for (int i = 0; i < 3; ++i) line += fmt::format(",{:.17g}", RadiansToDegrees(zxz(i)));
    line += fmt::format(",{:.17g}", s.energy);
    out << line << '\n';
  }
}

}  // namespace boomerang
