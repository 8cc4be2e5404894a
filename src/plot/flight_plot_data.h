// The quantities the flight pictures show, one row per plotted sample, taken from a
// FlightResult's recorded samples (thinned to keep the pictures small).
#ifndef BOOMERANG_PLOT_FLIGHT_PLOT_DATA_H_
#define BOOMERANG_PLOT_FLIGHT_PLOT_DATA_H_

#include <vector>

#include "boomerang/flight/flight_result.h"

namespace boomerang::plot {

struct FlightPlotRow {
  double time_s = 0.0;
  double x_m = 0.0;  // Position of G, inertial frame.
  double y_m = 0.0;
  double z_m = 0.0;                    // Height above the ground.
  double horizontal_distance_m = 0.0;  // sqrt(x^2 + y^2): distance from the thrower's vertical.
  double speed_mps = 0.0;              // |V_G|, inertial (ground) speed.
  double spin_rev_per_s = 0.0;         // omega_3 (body rate about the normal) / 2 pi.
  // 90 deg - i, with i the inclination of the plane (the angle between the upper-face normal and
  // Z): 90 flat with the upper face up, 0 plane vertical, negative upper face down. At release it
  // is the throw's layover when the elevation is 0 (sin = sin(layover) cos(elevation)).
  double layover_deg = 0.0;
};

// The row of one sample.
FlightPlotRow PlotRowFromSample(const FlightSample& sample);

// The samples at least min_spacing_s apart in time (greedily from the first), always with the
// first and the last, so that the curves start at the release and end where the flight ended.
// min_spacing_s <= 0 keeps every sample. Empty when the flight recorded no samples.
std::vector<FlightPlotRow> ThinnedPlotRows(const FlightResult& flight, double min_spacing_s);

}  // namespace boomerang::plot

#endif  // BOOMERANG_PLOT_FLIGHT_PLOT_DATA_H_
