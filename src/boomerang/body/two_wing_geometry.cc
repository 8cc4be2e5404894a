#include "boomerang/body/two_wing_geometry.h"

#include <fmt/format.h>

#include <Eigen/LU>  // inverse
#include <cmath>
#include <stdexcept>

namespace boomerang {
namespace {

double CgOffset(const BoomerangShape& s) {
  const double big_l = s.arm_length;
  const double l = s.arm_width;
  // [1] with sigma/m = 1 / (2 L l + l^2): the first moment of the planform about the inner edges.
  return (big_l * big_l * l + 3.0 * big_l * l * l + l * l * l) / (2.0 * (2.0 * big_l * l + l * l)) -
         l;
}

}  // namespace

Eigen::Matrix3d PlateRectangleInertia(double areal_density, const PlanformRectangle& r) {
  // Moments of x and y over [a, b]: ∫ 1, ∫ x, ∫ x^2.
  const double wx = r.x_max - r.x_min, wy = r.y_max - r.y_min;
  const double mx1 = (r.x_max * r.x_max - r.x_min * r.x_min) / 2.0;
  const double my1 = (r.y_max * r.y_max - r.y_min * r.y_min) / 2.0;
  const double mx2 = (std::pow(r.x_max, 3) - std::pow(r.x_min, 3)) / 3.0;
  const double my2 = (std::pow(r.y_max, 3) - std::pow(r.y_min, 3)) / 3.0;
  const double ixx = areal_density * my2 * wx;    // ∬ y^2
  const double iyy = areal_density * mx2 * wy;    // ∬ x^2
  const double ixy = -areal_density * mx1 * my1;  // -∬ x y
  Eigen::Matrix3d inertia;
  inertia << ixx, ixy, 0.0, ixy, iyy, 0.0, 0.0, 0.0, ixx + iyy;
  return inertia;
}

bool TwoWingGeometry::IsValid(const BoomerangShape& s, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  const double values[] = {s.arm_length, s.arm_width, s.thickness, s.areal_density};
  for (double v : values) {
    if (!std::isfinite(v) || v <= 0.0) {
      return fail(fmt::format(
          "boomerang sizes must be positive and finite (arm_length {}, arm_width {}, thickness {}, "
          "areal_density {})",
          s.arm_length, s.arm_width, s.thickness, s.areal_density));
    }
  }
  if (s.arm_width >= s.arm_length) {
    return fail(fmt::format("arm_width {} m must be smaller than arm_length {} m", s.arm_width,
                            s.arm_length));
  }
  // b <= 0 puts G inside the elbow square (l > 0.618 L): the paper's lifting spans x > 0 and
  // y > 0 would then start inside the elbow, and its model no longer describes the shape.
  if (CgOffset(s) <= 0.0) {
    return fail(
        fmt::format("arm_width {} m is too wide for arm_length {} m: the centre of "
                    "gravity falls inside the elbow (arm_width must be below 0.618 "
                    "arm_length)",
                    s.arm_width, s.arm_length));
  }
  return true;
}

TwoWingGeometry::TwoWingGeometry(const BoomerangShape& shape) : shape_(shape) {
  std::string error;
  if (!IsValid(shape, &error)) throw std::invalid_argument("TwoWingGeometry: " + error);
  const double big_l = shape.arm_length, l = shape.arm_width;
  mass_ = shape.areal_density * (2.0 * big_l * l + l * l);
  cg_offset_ = CgOffset(shape);
  inertia_body_ = PlateRectangleInertia(shape.areal_density, arm1()) +
                  PlateRectangleInertia(shape.areal_density, arm2());
  inverse_inertia_body_ = inertia_body_.inverse();
}

PlanformRectangle TwoWingGeometry::arm1() const {
  const double b = cg_offset_, l = shape_.arm_width;
  return {-b - l, shape_.arm_length - b, -b - l, -b};
}

PlanformRectangle TwoWingGeometry::arm2() const {
  const double b = cg_offset_, l = shape_.arm_width;
  return {-b - l, -b, -b, shape_.arm_length - b};
}

}  // namespace boomerang
