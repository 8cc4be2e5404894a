// Any flat (or coned) boomerang made of straight arms: its mass properties by exact integration
// of the planform polygons, and the arms' aerodynamic strips, all in the body frame with its
// origin at the centre of gravity G (model.md §6).
#ifndef BOOMERANG_BODY_PLANFORM_H_
#define BOOMERANG_BODY_PLANFORM_H_

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/model/problem.h"

namespace boomerang {

// One arm as the aerodynamics see it: a straight strip in the body frame.
struct AeroStrip {
  Eigen::Vector3d root_body;    // [m] from G: where the load line starts.
  Eigen::Vector3d span_body;    // unit, outward along the arm.
  Eigen::Vector3d chord_body;   // unit, towards the leading edge (the direction of motion when the
                                // boomerang spins the way its handedness says).
  Eigen::Vector3d normal_body;  // unit, out of the upper (lifting) face: chord x normal = span
                                // for a right-handed arm.
  double length = 0.0;          // [m]
  double root_chord = 0.0;      // [m]
  double tip_chord = 0.0;       // [m]
};

// A polygon of the planform in the plane of its arm: vertices in (span, chord) coordinates [m]
// about the arm's root, anticlockwise.
using ArmPolygon = std::vector<Eigen::Vector2d>;

// Area, first and second moments of a polygon: ∫ 1, ∫ u, ∫ v, ∫ u^2, ∫ u v, ∫ v^2, exactly.
struct PolygonMoments {
  double area = 0.0;
  double u = 0.0, v = 0.0;
  double uu = 0.0, uv = 0.0, vv = 0.0;
};
PolygonMoments IntegratePolygon(const ArmPolygon& polygon);

// The part of a convex polygon on the side n . (p - point) >= 0 of a line (Sutherland-Hodgman).
ArmPolygon ClipPolygon(const ArmPolygon& polygon, const Eigen::Vector2d& point,
                       const Eigen::Vector2d& inward_normal);

// The planform's key in problem files ("two_wing", "v_shape", ...) and in words ("two-wing").
std::string_view ToString(PlanformKind kind);
std::string_view PlanformWords(PlanformKind kind);

class Planform {
 public:
  // Precondition: IsValid(shape, &error); throws std::invalid_argument otherwise.
  explicit Planform(const BoomerangShape& shape);

  // Why a shape cannot be built (non-finite or non-positive sizes, a chord not smaller than its
  // arm, a fold angle out of [45, 170] degrees, no arms, a mass or an inertia that is not
  // physical).
  static bool IsValid(const BoomerangShape& shape, std::string* error);
  // Whether a measured inertia about G can be a rigid body's: finite, symmetric, principal
  // moments positive and each at most the sum of the other two (the triangle inequality).
  static bool IsRigidBodyInertia(const Eigen::Matrix3d& inertia, std::string* error);

  double mass() const { return mass_; }  // [kg]
  double area() const { return area_; }  // [m^2]
  // G in the planform's own coordinates (those of ArmSpec::root) [m]; z is out of the plane.
  const Eigen::Vector3d& centre_of_gravity_planform() const { return cg_planform_; }
  const Eigen::Matrix3d& inertia_body() const { return inertia_body_; }  // about G [kg m^2]
  const std::vector<AeroStrip>& strips() const { return strips_; }
  // The largest distance from G of any strip's tip [m]: the radius R of the tip-speed ratio.
  double tip_radius() const { return tip_radius_; }
  // +1 right-handed, -1 left-handed: the sign of the spin that moves the leading edges forward.
  double spin_sign() const { return spin_sign_; }

 private:
  double mass_ = 0.0;
  double area_ = 0.0;
  Eigen::Vector3d cg_planform_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_body_ = Eigen::Matrix3d::Zero();
  std::vector<AeroStrip> strips_;
  double tip_radius_ = 0.0;
  double spin_sign_ = 1.0;
};

}  // namespace boomerang

#endif  // BOOMERANG_BODY_PLANFORM_H_
