// The flight picture: one or several flights on one figure of seven panels (eight with the
// optimizer's progress): from above (X-Y, with the thrower, each catch point and catch radius,
// and a wind arrow when there is wind), from the side (height against horizontal distance), in
// 3-D, and height, speed, spin and layover against time; one curve per flight in every panel.
#ifndef BOOMERANG_PLOT_FLIGHT_FIGURE_H_
#define BOOMERANG_PLOT_FLIGHT_FIGURE_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "boomerang/flight/flight_result.h"
#include "boomerang/model/problem.h"
#include "boomerang/search/optimization_summary.h"
#include "plot/flight_plot_data.h"
#include "plot/gnuplot_process.h"
#include "plot/picture_format.h"
#include "plot/rendered_picture.h"

namespace boomerang::plot {

// Samples of the pictures every 0.02 s: smooth at the flights' turning rates (a loop takes
// seconds) and small files. The nutation (about 0.06 s) is drawn with three points a period;
// the CSV has every sample.
inline constexpr double kDefaultPlotSpacingS = 0.02;

struct FlightCurve {
  std::string label;  // In the key; any text (it is quoted for gnuplot).
  std::vector<FlightPlotRow> rows;
  Eigen::Vector3d catch_point = Eigen::Vector3d::Zero();  // [m], inertial.
  double catch_radius_m = 0.0;  // The miss that counts as a return; 0 draws no circle.
  Eigen::Vector2d wind_velocity_mps = Eigen::Vector2d::Zero();  // Horizontal air velocity.
};

// The flight of a problem, thinned to min_spacing_s, with the problem's catch point and wind, and
// a circle of catch_radius_m [m] round the catch point (the commands pass optimize.tolerance, the
// miss that counts as a return; 0 draws none).
FlightCurve MakeFlightCurve(std::string label, const Problem& problem, const FlightResult& flight,
                            double catch_radius_m, double min_spacing_s);

// One point of the optimizer's progress: the best miss after `evaluation` simulations.
struct MissHistoryPoint {
  bool local = false;      // false: the global stage; true: Ceres' polish.
  long evaluation = 0;     // Counted over both stages: the local stage continues the count.
  double best_miss_m = 0;  // [m]
};
// OptimizationSummary::history on one evaluation axis (global evaluations, then the local
// stage's after them).
std::vector<MissHistoryPoint> MissHistoryPoints(const OptimizationSummary& summary);

struct FlightFigure {
  std::string title;
  std::vector<FlightCurve> flights;            // Precondition: at least one, each with rows.
  std::vector<MissHistoryPoint> miss_history;  // Empty: no optimizer panel.
};

inline constexpr int kFlightFigureWidthPx = 1200;
inline constexpr int kFlightFigureHeightPx = 1500;

// The gnuplot script (after the terminal lines) that draws the figure. Flight k's samples are
// the inline data block $flight<k> (k from 1), columns as in FlightPlotRow: time, x, y, z,
// horizontal distance, speed, spin, layover. Throws std::invalid_argument when a precondition
// of FlightFigure does not hold.
std::string FlightFigureScript(const FlightFigure& figure);

// Draws the figure with gnuplot (RenderWithGnuplot).
RenderedPicture RenderFlightFigure(const FlightFigure& figure, PictureFormat format,
                                   const GnuplotRun& run = {});

}  // namespace boomerang::plot

#endif  // BOOMERANG_PLOT_FLIGHT_FIGURE_H_
