// The dispersion picture: where many perturbed throws come back, seen from above, with the
// 1-, 2- and 3-sigma ellipses of their spread and the catch point. The caller gives plain
// points and ellipse parameters (SI units, radians), so the statistics stay with whoever
// computes them.
#ifndef BOOMERANG_PLOT_DISPERSION_FIGURE_H_
#define BOOMERANG_PLOT_DISPERSION_FIGURE_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "boomerang/dispersion/dispersion.h"
#include "plot/gnuplot_process.h"
#include "plot/picture_format.h"
#include "plot/rendered_picture.h"

namespace boomerang::plot {

// The library's n-sigma error ellipse (boomerang/dispersion/dispersion.h): centre, semi-axes,
// orientation.
using DispersionEllipse = ErrorEllipse;

struct DispersionFigure {
  std::string title;
  std::vector<Eigen::Vector2d> return_points_m;  // X, Y of each throw's return point.
  std::vector<DispersionEllipse> ellipses;
  std::optional<Eigen::Vector2d> catch_point_m;
  double catch_radius_m = 0.0;  // 0: no circle.
};

// Each ellipse is drawn as this many straight pieces.
inline constexpr int kEllipseSegments = 120;
inline constexpr int kDispersionFigureWidthPx = 800;
inline constexpr int kDispersionFigureHeightPx = 800;

// The points of ellipse e's outline, kEllipseSegments + 1 of them (closed: last = first).
std::vector<Eigen::Vector2d> EllipseOutline(const DispersionEllipse& e);

// The gnuplot script (after the terminal lines): the points are the data block $points (x y),
// ellipse k (from 1) is $ellipse<k>. Throws std::invalid_argument for a negative or non-finite
// semi-axis.
std::string DispersionFigureScript(const DispersionFigure& figure);

RenderedPicture RenderDispersionFigure(const DispersionFigure& figure, PictureFormat format,
                                       const GnuplotRun& run = {});

}  // namespace boomerang::plot

#endif  // BOOMERANG_PLOT_DISPERSION_FIGURE_H_
