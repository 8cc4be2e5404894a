#include "plot/family_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "plot/gnuplot_script.h"

namespace boomerang::plot {
namespace {

struct Panel {
  double x, y, width, height;
};

std::string BeginPanel(const Panel& p, std::string_view title) {
  return fmt::format(
      "reset\nset origin {},{}\nset size {},{}\nset grid lc rgb '#d0d0d0' lw 1\n"
      "set title {}\nunset key\n",
      p.x, p.y, p.width, p.height, GnuplotQuoted(title));
}

// Viridis-like, from dark (least forgiving) to yellow (most); `negative` turns it round for a
// scale on which larger is worse.
std::string Palette(const FamilyFigure& f) {
  return fmt::format(
      "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', "
      "1 '#fde725'){}\nset cblabel {}\n",
      f.larger_is_more_forgiving ? "" : " negative", GnuplotQuoted(f.colour_label));
}

std::string Band(const FamilyFigure& f) {
  if (!f.x_band) return "";
  return fmt::format(
      "set object 1 rect from {},graph 0 to {},graph 1 behind fc rgb '#ececec' fs solid "
      "noborder\nset label 1 {} at {},graph 0.96 center tc rgb '#707070'\n",
      GnuplotNumber((*f.x_band)(0)), GnuplotNumber((*f.x_band)(1)), GnuplotQuoted(f.x_band_label),
      GnuplotNumber(0.5 * ((*f.x_band)(0) + (*f.x_band)(1))));
}

// The members against x, joined curve by curve, coloured by forgiveness; column 3 or 4 of
// $members (y1 or y2), or 5 (the forgiveness itself).
std::string MembersPanel(const FamilyFigure& f, int curves, const Panel& panel,
                         std::string_view title, std::string_view y_label, int column) {
  std::string s = BeginPanel(panel, title);
  s += fmt::format("set xlabel {}\nset ylabel {}\n", GnuplotQuoted(f.x_label),
                   GnuplotQuoted(y_label));
  s += Palette(f) + Band(f);
  std::string plot = "plot ";
  for (int k = 1; k <= curves; ++k) {
    plot += fmt::format("$curve{} using {}:{} with lines lc rgb '#a0a0a0' lw 1 notitle, ", k, 1,
                        column - 1);
  }
  plot += fmt::format("$members using 2:{}:5 with points pt 7 ps 1.3 lc palette notitle", column);
  return s + plot + "\n";
}

std::string TracksPanel(const FamilyFigure& f, const Panel& panel) {
  std::string title = "Ground tracks (circle: catch point";
  const double wind = f.wind_velocity_mps.norm();
  if (wind > 0.0) {
    title += fmt::format(
        "; wind {:.1f} m/s to azimuth {:.0f} deg", wind,
        std::atan2(f.wind_velocity_mps(1), f.wind_velocity_mps(0)) * 180.0 / std::numbers::pi);
  }
  title += ")";
  std::string s = BeginPanel(panel, title);
  // The key below the panel, so that the tracks keep the panel's width at equal scales.
  s += "set xlabel 'X [m]'\nset ylabel 'Y [m]'\nset size ratio -1\n"
       "set key outside below horizontal maxcols 2 samplen 2 font ',9'\n";
  s += "set label at 0,0 point pt 7 ps 1.2 lc rgb '#000000'\n";
  s += fmt::format("set label at {},{} point pt 6 ps 2 lc rgb '#000000'\n",
                   GnuplotNumber(f.catch_point_m(0)), GnuplotNumber(f.catch_point_m(1)));
  if (f.tracks.empty()) return s + "plot [0:1] [0:1] NaN notitle\n";
  std::string plot = "plot ";
  for (size_t k = 0; k < f.tracks.size(); ++k) {
    if (k > 0) plot += ", \\\n    ";
    plot += fmt::format("$track{} using 1:2 with lines lw 2 lc rgb '{}' title {}", k + 1,
                        CurveColour(k), GnuplotQuoted(f.tracks[k].label));
  }
  return s + plot + "\n";
}

}  // namespace

std::string FamilyFigureScript(const FamilyFigure& figure) {
  if (figure.points.empty()) {
    throw std::invalid_argument("FamilyFigureScript: the figure needs at least one member");
  }
  std::vector<std::vector<double>> rows;
  std::map<int, std::vector<std::vector<double>>> curves;
  for (const FamilyFigurePoint& p : figure.points) {
    // The colour may be unknown (NaN: a member whose forgiveness a limit or Ctrl-C cut short):
    // gnuplot then leaves that member's point out of the forgiveness panel.
    for (double v : {p.x, p.y1, p.y2}) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument("FamilyFigureScript: every coordinate must be finite");
      }
    }
    if (std::isinf(p.colour)) {
      throw std::invalid_argument("FamilyFigureScript: a colour must be finite or NaN (unknown)");
    }
    rows.push_back({static_cast<double>(p.curve), p.x, p.y1, p.y2, p.colour});
    curves[p.curve].push_back({p.x, p.y1, p.y2, p.colour});
  }
  std::string s = "set encoding utf8\n";
  s += GnuplotDataBlock("members", rows);
  int k = 0;
  for (const auto& [curve, points] : curves) {
    s += GnuplotDataBlock(fmt::format("curve{}", ++k), points);
  }
  for (size_t t = 0; t < figure.tracks.size(); ++t) {
    std::vector<std::vector<double>> track;
    for (const Eigen::Vector2d& xy : figure.tracks[t].xy_m) track.push_back({xy(0), xy(1)});
    if (track.empty()) track.push_back({0.0, 0.0});
    s += GnuplotDataBlock(fmt::format("track{}", t + 1), track);
  }
  const int n = static_cast<int>(curves.size());
  s += fmt::format("set multiplot title {}\n", GnuplotQuoted(figure.title));
  s += MembersPanel(figure, n, {0.0, 0.48, 0.5, 0.47}, figure.y1_label + " along the family",
                    figure.y1_label, 3);
  s += MembersPanel(figure, n, {0.5, 0.48, 0.5, 0.47}, figure.y2_label + " along the family",
                    figure.y2_label, 4);
  s += MembersPanel(figure, n, {0.0, 0.0, 0.5, 0.47}, "How forgiving each member is",
                    figure.colour_label, 5);
  s += TracksPanel(figure, {0.5, 0.0, 0.5, 0.47});
  s += "unset multiplot\n";
  return s;
}

RenderedPicture RenderFamilyFigure(const FamilyFigure& figure, PictureFormat format,
                                   const GnuplotRun& run) {
  return RenderWithGnuplot(FamilyFigureScript(figure), format, kFamilyFigureWidthPx,
                           kFamilyFigureHeightPx, run);
}

}  // namespace boomerang::plot
