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

#include "plot/picture_format.h"
#include "plot/rendered_picture.h"

namespace boomerang::plot {

// The ellipse (p - c)^T R(angle) diag(1/a^2, 1/b^2) R(angle)^T (p - c) = 1 in the horizontal
// plane: semi-axis a along the direction `angle_rad` from X towards Y, b across it.
struct DispersionEllipse {
  double sigma_level = 1.0;  // 1, 2, 3...: for the key ("2 sigma").
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double semi_axis_a_m = 0.0;  // >= 0
  double semi_axis_b_m = 0.0;  // >= 0
  double angle_rad = 0.0;
};

// The k-sigma ellipse of a 2x2 covariance [m^2] (symmetric, positive semi-definite): semi-axes
// k sqrt(eigenvalues), along the eigenvectors.
DispersionEllipse EllipseFromCovariance(const Eigen::Vector2d& center_m,
                                        const Eigen::Matrix2d& covariance_m2, double k_sigma);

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

RenderedPicture RenderDispersionFigure(const DispersionFigure& figure, PictureFormat format);

}  // namespace boomerang::plot

#endif  // BOOMERANG_PLOT_DISPERSION_FIGURE_H_
