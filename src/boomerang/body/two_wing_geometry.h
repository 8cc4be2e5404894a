// Mass properties of the paper's two-wing boomerang (model.md §3): two arms of length L and
// chord l at right angles, joined by an l x l elbow square, of uniform areal density sigma.
// The body frame has its origin at the centre of gravity G, x along arm 1, y along arm 2.
#ifndef BOOMERANG_BODY_TWO_WING_GEOMETRY_H_
#define BOOMERANG_BODY_TWO_WING_GEOMETRY_H_

#include <Eigen/Core>
#include <string>

#include "boomerang/model/problem.h"

namespace boomerang {

// An axis-aligned rectangle of the planform in body coordinates [m].
struct PlanformRectangle {
  double x_min, x_max, y_min, y_max;
};

class TwoWingGeometry {
 public:
  // Precondition: IsValid(shape, &error); throws std::invalid_argument otherwise.
  explicit TwoWingGeometry(const BoomerangShape& shape);

  // Why a shape cannot be a boomerang (non-positive or non-finite sizes, a chord not smaller than
  // the arm, a thickness not smaller than the chord, a centre of gravity inside the elbow).
  static bool IsValid(const BoomerangShape& shape, std::string* error);

  const BoomerangShape& shape() const { return shape_; }
  double mass() const { return mass_; }  // m = sigma (2 L l + l^2) [kg]  (model.md §3)
  // b: distance from G to each inner edge of the arms, along the elbow's diagonal [m]  ([1]).
  double cg_offset() const { return cg_offset_; }
  // L_b = L - b: the lifting span of each arm, from G's axis to the tip [m].
  double lifting_span() const { return shape_.arm_length - cg_offset_; }
  // b + l/2: distance from G to each arm's mid-chord (lift) line [m].
  double lift_line_offset() const { return cg_offset_ + 0.5 * shape_.arm_width; }
  // Inertia about G in the body frame [kg m^2], by exact integration of [2].
  const Eigen::Matrix3d& inertia_body() const { return inertia_body_; }
  const Eigen::Matrix3d& inverse_inertia_body() const { return inverse_inertia_body_; }
  // The two rectangles (arm 1 with the elbow, arm 2) in body coordinates.
  PlanformRectangle arm1() const;
  PlanformRectangle arm2() const;

 private:
  BoomerangShape shape_;
  double mass_;
  double cg_offset_;
  Eigen::Matrix3d inertia_body_;
  Eigen::Matrix3d inverse_inertia_body_;
};

// sigma ∬ (r^T r I3 - r r^T) dx dy over one rectangle of a flat plate (z = 0), exactly.
Eigen::Matrix3d PlateRectangleInertia(double areal_density, const PlanformRectangle& rect);

}  // namespace boomerang

#endif  // BOOMERANG_BODY_TWO_WING_GEOMETRY_H_
