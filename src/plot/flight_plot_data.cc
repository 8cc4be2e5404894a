#include "plot/flight_plot_data.h"

#include <algorithm>
#include <cmath>

#include "boomerang/core/units.h"
#include "boomerang/model/attitude.h"

namespace boomerang::plot {

FlightPlotRow PlotRowFromSample(const FlightSample& sample) {
  const StateVector<double>& x = sample.state;
  FlightPlotRow row;
  row.time_s = sample.time;
  row.x_m = x(StateIndex::kPosition);
  row.y_m = x(StateIndex::kPosition + 1);
  row.z_m = x(StateIndex::kPosition + 2);
  row.horizontal_distance_m = std::hypot(row.x_m, row.y_m);
  row.speed_mps = VelocityInertial(x).norm();
  row.spin_rev_per_s = RadPerSecondToRevPerSecond(x(StateIndex::kOmega + 2));
  // The Z component of the body normal is R_bi(2, 2) = cos i; asin of it is 90 deg - i, and
  // the clamp guards against a rounding step just beyond 1.
  const Quaternion4<double> q = AttitudeQuaternion(x);
  const double normal_z = std::clamp(RotationBodyFromInertial<double>(q)(2, 2), -1.0, 1.0);
  row.layover_deg = RadiansToDegrees(std::asin(normal_z));
  return row;
}

std::vector<FlightPlotRow> ThinnedPlotRows(const FlightResult& flight, double min_spacing_s) {
  std::vector<FlightPlotRow> rows;
  const std::vector<FlightSample>& samples = flight.samples;
  if (samples.empty()) return rows;
  // Half a nanosecond of slack: sample times are sums of output intervals, not exact multiples.
  const double slack = 5e-10;
  double last_time = samples.front().time;
  rows.push_back(PlotRowFromSample(samples.front()));
  for (size_t i = 1; i + 1 < samples.size(); ++i) {
    if (samples[i].time - last_time >= min_spacing_s - slack) {
      rows.push_back(PlotRowFromSample(samples[i]));
      last_time = samples[i].time;
    }
  }
  if (samples.size() > 1) rows.push_back(PlotRowFromSample(samples.back()));
  return rows;
}

}  // namespace boomerang::plot
