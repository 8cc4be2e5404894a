// The family picture (`boomerang family --plot`): the members across their parameters, coloured
// by how forgiving each is, and the ground tracks of a few of them. Four panels: the first traced
// parameter (the direction from the wind, when the azimuth is free in wind) against each of the
// other two, the forgiveness along the family, and the flights from above. The caller gives plain
// numbers in the units of the axes' labels, so the figure knows nothing of how they were found.
#ifndef BOOMERANG_PLOT_FAMILY_FIGURE_H_
#define BOOMERANG_PLOT_FAMILY_FIGURE_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "plot/gnuplot_process.h"
#include "plot/picture_format.h"
#include "plot/rendered_picture.h"

namespace boomerang::plot {

struct FamilyFigurePoint {
  int curve = 0;        // members of one curve are joined by a line, in order
  double x = 0.0;       // the first axis
  double y1 = 0.0;      // the first panel's vertical axis
  double y2 = 0.0;      // the second panel's
  double colour = 0.0;  // how forgiving, on the colour scale; NaN: unknown (not drawn)
};

struct FamilyTrack {
  std::string label;                  // in the key
  std::vector<Eigen::Vector2d> xy_m;  // the ground track, X and Y [m]
};

struct FamilyFigure {
  std::string title;
  std::string x_label, y1_label, y2_label;
  std::string colour_label;
  // The colour scale runs from the least to the most forgiving; false when larger values are
  // less forgiving (a miss), so that the most forgiving members take the same colour either way.
  bool larger_is_more_forgiving = true;
  std::vector<FamilyFigurePoint> points;  // Precondition: at least one
  // A band of the first axis to shade (the throwers' 30-70 deg right of the wind), if any.
  std::optional<Eigen::Vector2d> x_band;
  std::string x_band_label;
  std::vector<FamilyTrack> tracks;
  Eigen::Vector2d catch_point_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d wind_velocity_mps = Eigen::Vector2d::Zero();
};

inline constexpr int kFamilyFigureWidthPx = 1200;
inline constexpr int kFamilyFigureHeightPx = 1000;

// The gnuplot script (after the terminal lines): the points are the data block $members
// (curve, x, y1, y2, colour), curve k's line $curve<k>, track k's $track<k> (from 1). Throws
// std::invalid_argument without points or with a non-finite coordinate (a NaN colour is an
// unknown forgiveness: that point is left out of the forgiveness panel).
std::string FamilyFigureScript(const FamilyFigure& figure);

RenderedPicture RenderFamilyFigure(const FamilyFigure& figure, PictureFormat format,
                                   const GnuplotRun& run = {});

}  // namespace boomerang::plot

#endif  // BOOMERANG_PLOT_FAMILY_FIGURE_H_
