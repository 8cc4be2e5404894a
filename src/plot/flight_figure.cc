#include "plot/flight_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/gnuplot_process.h"
#include "plot/gnuplot_script.h"

namespace boomerang::plot {
namespace {

// Where a panel sits on the canvas, in screen fractions (origin bottom left).
struct Panel {
  double x, y, width, height;
};

// Every panel starts from gnuplot's defaults (reset keeps the terminal, the output and the
// line types), then takes the shared look.
std::string BeginPanel(const Panel& p, std::string_view title) {
  return fmt::format(
      "reset\n"
      "set origin {},{}\nset size {},{}\n"
      "set grid lc rgb '#d0d0d0' lw 1\n"
      "set title {}\n"
      "unset key\n",
      p.x, p.y, p.width, p.height, GnuplotQuoted(title));
}

// "plot $flight1 using ... lt 1 title '...', $flight2 ..." over every flight.
std::string PlotEveryFlight(const FlightFigure& figure, std::string_view command,
                            std::string_view using_columns, bool titled) {
  std::string s(command);
  s += ' ';
  for (size_t k = 0; k < figure.flights.size(); ++k) {
    if (k > 0) s += ", \\\n    ";
    s += fmt::format("$flight{} using {} with lines lt {} ", k + 1, using_columns, k + 1);
    s += titled ? "title " + GnuplotQuoted(figure.flights[k].label) : std::string("notitle");
  }
  return s;
}

// The horizontal extent of all the flights, the thrower (origin) included.
struct HorizontalBox {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  double extent() const { return std::max({x_max - x_min, y_max - y_min, 1.0}); }
};

HorizontalBox BoxOf(const FlightFigure& figure) {
  HorizontalBox box;
  for (const FlightCurve& f : figure.flights) {
    for (const FlightPlotRow& r : f.rows) {
      box.x_min = std::min(box.x_min, r.x_m);
      box.x_max = std::max(box.x_max, r.x_m);
      box.y_min = std::min(box.y_min, r.y_m);
      box.y_max = std::max(box.y_max, r.y_m);
    }
  }
  return box;
}

// One tick step for X and Y (equal scales): 1, 2 or 5 times a power of ten, about an eighth of
// the larger extent, so that a narrow axis does not crowd its labels.
double TickStep(double extent) {
  const double raw = extent / 8.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10.0 * decade;
}

std::string TopView(const FlightFigure& figure, const Panel& panel) {
  std::string s = BeginPanel(panel, "From above (dot: thrower; circle: catch point and radius)");
  s += "set xlabel 'X [m]'\nset ylabel 'Y [m]'\nset size ratio -1\n";
  s += "set key at screen 0.5, screen 0.965 center top horizontal samplen 2 box opaque\n";
  s += "set label at 0,0 point pt 7 ps 1.2 lc rgb '#000000'\n";
  const HorizontalBox box = BoxOf(figure);
  const double extent = box.extent();
  const double step = TickStep(extent);
  s += fmt::format("set xtics {0}\nset ytics {0}\n", GnuplotNumber(step));
  int wind_arrows = 0;
  for (size_t k = 0; k < figure.flights.size(); ++k) {
    const FlightCurve& f = figure.flights[k];
    const std::string colour(CurveColour(k));
    s += fmt::format("set label at {},{} point pt 6 ps 1.5 lc rgb '{}'\n",
                     GnuplotNumber(f.catch_point(0)), GnuplotNumber(f.catch_point(1)), colour);
    if (f.catch_radius_m > 0.0) {
      s += fmt::format(
          "set object circle at {},{} size {} front fillstyle empty border lc rgb '{}' lw 1\n",
          GnuplotNumber(f.catch_point(0)), GnuplotNumber(f.catch_point(1)),
          GnuplotNumber(f.catch_radius_m), colour);
    }
    const double wind = f.wind_velocity_mps.norm();
    if (wind > 0.0) {
      // The arrow shows where the air goes, near the top left corner of the flights' box, a
      // sixth of the box long, one under the other when several flights have wind.
      const Eigen::Vector2d direction = f.wind_velocity_mps / wind;
      const double length = extent / 6.0;
      const double x0 = box.x_min + 0.5 * length;
      const double y0 = box.y_max - (0.5 + 0.8 * wind_arrows) * length;
      const std::string arrow_colour = figure.flights.size() == 1 ? "#000000" : colour;
      s += fmt::format(
          "set arrow from {},{} to {},{} head filled size screen 0.012,25 lw 2 lc rgb '{}'\n",
          GnuplotNumber(x0 - 0.5 * length * direction(0)),
          GnuplotNumber(y0 - 0.5 * length * direction(1)),
          GnuplotNumber(x0 + 0.5 * length * direction(0)),
          GnuplotNumber(y0 + 0.5 * length * direction(1)), arrow_colour);
      s += fmt::format("set label {} at {},{} offset 0,1 center front tc rgb '{}'\n",
                       GnuplotQuoted(fmt::format("wind {:.1f} m/s", wind)), GnuplotNumber(x0),
                       GnuplotNumber(y0), arrow_colour);
      ++wind_arrows;
    }
  }
  s += PlotEveryFlight(figure, "plot", "2:3", true) + "\n";
  return s;
}

std::string ThreeDView(const FlightFigure& figure, const Panel& panel) {
  std::string s = BeginPanel(panel, "In 3-D (grey: the ground tracks)");
  s += "set xlabel 'X [m]'\nset ylabel 'Y [m]'\nset zlabel 'Z [m]' rotate parallel\n"
       "set view 60,330,1.4,1.0\nset view equal xyz\nset xyplane at 0\nset zrange [0:*]\n";
  s += "set label at 0,0,0 point pt 7 ps 1.2 lc rgb '#000000'\n";
  s += fmt::format("set xtics {0}\nset ytics {0}\n",
                   GnuplotNumber(TickStep(BoxOf(figure).extent())));
  std::string plot = "splot ";
  for (size_t k = 0; k < figure.flights.size(); ++k) {
    plot +=
        fmt::format("$flight{} using 2:3:(0) with lines lc rgb '#c0c0c0' lw 1 notitle, ", k + 1);
  }
  s += PlotEveryFlight(figure, plot, "2:3:4", false) + "\n";
  return s;
}

std::string SideView(const FlightFigure& figure, const Panel& panel) {
  std::string s = BeginPanel(panel, "From the side");
  s += "set xlabel 'horizontal distance from the thrower [m]'\nset ylabel 'height Z [m]'\n"
       "set xrange [0:*]\nset yrange [0:*]\n";
  s += PlotEveryFlight(figure, "plot", "5:4", false) + "\n";
  return s;
}

std::string AgainstTime(const FlightFigure& figure, const Panel& panel, std::string_view title,
                        std::string_view ylabel, int column, std::string_view extra) {
  std::string s = BeginPanel(panel, title);
  s += fmt::format("set xlabel 'time [s]'\nset ylabel {}\nset xrange [0:*]\n{}",
                   GnuplotQuoted(ylabel), extra);
  s += PlotEveryFlight(figure, "plot", fmt::format("1:{}", column), false) + "\n";
  return s;
}

std::string MissHistory(const FlightFigure& figure, const Panel& panel) {
  std::string s = BeginPanel(panel, "The optimizer: best miss so far");
  s += "set xlabel 'simulations (global stage, then local)'\nset ylabel 'best miss [m]'\n"
       "set logscale y\nset format y '%.0e'\nset key top right box\n";
  std::vector<std::vector<double>> global_rows, local_rows;
  for (const MissHistoryPoint& p : figure.miss_history) {
    // A logarithmic axis cannot show a miss of exactly 0.
    if (!(p.best_miss_m > 0.0)) continue;
    (p.local ? local_rows : global_rows)
        .push_back({static_cast<double>(p.evaluation), p.best_miss_m});
  }
  s += GnuplotDataBlock("history_global", global_rows);
  s += GnuplotDataBlock("history_local", local_rows);
  std::string plot = "plot ";
  if (!global_rows.empty()) {
    plot += "$history_global using 1:2 with steps lw 2 lc rgb '#000000' title 'global', ";
  }
  if (!local_rows.empty()) {
    plot += "$history_local using 1:2 with points pt 7 ps 1.2 lc rgb '#e00000' title 'local'";
  }
  if (global_rows.empty() && local_rows.empty()) {
    plot = "set label 'no improvement recorded' at graph 0.5,0.5 center\nplot [0:1] [1:10] NaN";
  }
  while (!plot.empty() && (plot.back() == ' ' || plot.back() == ',')) plot.pop_back();
  s += plot + "\n";
  return s;
}

}  // namespace

FlightCurve MakeFlightCurve(std::string label, const Problem& problem, const FlightResult& flight,
                            double catch_radius_m, double min_spacing_s) {
  FlightCurve curve;
  curve.label = std::move(label);
  curve.rows = ThinnedPlotRows(flight, min_spacing_s);
  curve.catch_point = problem.CatchPoint();
  curve.catch_radius_m = catch_radius_m;
  curve.wind_velocity_mps = problem.environment.WindVelocityInertial().head<2>();
  return curve;
}

std::vector<MissHistoryPoint> MissHistoryPoints(const OptimizationSummary& summary) {
  std::vector<MissHistoryPoint> points;
  for (const MissHistoryEntry& e : summary.history) {
    const bool local = e.stage == OptimizerStage::kLocal;
    points.push_back(
        {local, local ? summary.global_evaluations + e.evaluation : e.evaluation, e.best_miss});
  }
  return points;
}

std::string FlightFigureScript(const FlightFigure& figure) {
  if (figure.flights.empty()) {
    throw std::invalid_argument("FlightFigureScript: the figure needs at least one flight");
  }
  std::string s = "set encoding utf8\n";
  for (size_t k = 0; k < figure.flights.size(); ++k) {
    if (figure.flights[k].rows.empty()) {
      throw std::invalid_argument(fmt::format("FlightFigureScript: flight {} ({}) has no samples",
                                              k + 1, figure.flights[k].label));
    }
    s += fmt::format("set linetype {} lc rgb '{}' lw 2\n", k + 1, CurveColour(k));
  }
  for (size_t k = 0; k < figure.flights.size(); ++k) {
    std::vector<std::vector<double>> rows;
    rows.reserve(figure.flights[k].rows.size());
    for (const FlightPlotRow& r : figure.flights[k].rows) {
      rows.push_back({r.time_s, r.x_m, r.y_m, r.z_m, r.horizontal_distance_m, r.speed_mps,
                      r.spin_rev_per_s, r.layover_deg});
    }
    s += GnuplotDataBlock(fmt::format("flight{}", k + 1), rows);
  }
  // The view from above across the top (flights are often long along the throw), the 3-D and
  // side views (and the optimizer's progress) under it, then two rows against time. The top
  // 6 % holds the figure's title and the key.
  s += fmt::format("set multiplot title {}\n", GnuplotQuoted(figure.title));
  const bool history = !figure.miss_history.empty();
  const double third = history ? 1.0 / 3.0 : 0.5;
  s += TopView(figure, {0.0, 0.62, 1.0, 0.32});
  s += ThreeDView(figure, {0.0, 0.37, third, 0.25});
  s += SideView(figure, {third, 0.37, third, 0.25});
  if (history) s += MissHistory(figure, {2.0 * third, 0.37, third, 0.25});
  s += AgainstTime(figure, {0.0, 0.185, 0.5, 0.185}, "Height", "height Z [m]", 4,
                   "set yrange [0:*]\n");
  s += AgainstTime(figure, {0.5, 0.185, 0.5, 0.185}, "Speed", "speed |V| [m/s]", 6, "");
  s += AgainstTime(figure, {0.0, 0.0, 0.5, 0.185}, "Spin", "spin ω3 [rev/s]", 7, "");
  s += AgainstTime(figure, {0.5, 0.0, 0.5, 0.185}, "Layover (90 = flat, upper face up)",
                   "layover 90° - i [deg]", 8, "set yrange [-90:90]\nset ytics 30\n");
  s += "unset multiplot\n";
  return s;
}

RenderedPicture RenderFlightFigure(const FlightFigure& figure, PictureFormat format,
                                   const GnuplotRun& run) {
  return RenderWithGnuplot(FlightFigureScript(figure), format, kFlightFigureWidthPx,
                           kFlightFigureHeightPx, run);
}

}  // namespace boomerang::plot
