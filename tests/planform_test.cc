// Mass properties and strips of any planform: the exact two-wing figures, closed-form areas of
// the mitred built-in shapes, polygon moments against textbook formulas, overrides, mirroring.
#include "boomerang/body/planform.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "boomerang/body/two_wing_geometry.h"
#include "boomerang/core/units.h"
#include "boomerang/flight/simulation.h"

namespace boomerang {
namespace {

constexpr double kRoundoff = 1e-14;  // relative: a few dozen operations on numbers of order 1

BoomerangShape Shape(PlanformKind kind, double arm_length = 0.30, double chord = 0.05) {
  BoomerangShape s;
  s.planform = kind;
  s.arm_length = arm_length;
  s.arm_width = chord;
  return s;
}

TEST(Planform, TwoWingIntegratesToTheExactFiguresAndStripsOfModelSection6) {
  const BoomerangShape shape;  // the paper's: L 0.40, l 0.05, sigma 2.56
  const Planform planform(shape);
  const TwoWingGeometry exact(shape);
  const double l = shape.arm_width, big_l = shape.arm_length, b = exact.cg_offset();
  EXPECT_NEAR(planform.mass(), shape.areal_density * (2 * big_l * l + l * l), kRoundoff);
  EXPECT_LT((planform.inertia_body() - exact.inertia_body()).norm(),
            kRoundoff * exact.inertia_body().norm());
  // G sits on the elbow's diagonal, b + l from the outer corner.
  EXPECT_NEAR(planform.centre_of_gravity_planform().x(), b + l, kRoundoff);
  EXPECT_NEAR(planform.centre_of_gravity_planform().y(), b + l, kRoundoff);
  ASSERT_EQ(planform.strips().size(), 2u);
  const AeroStrip& arm1 = planform.strips()[0];
  const AeroStrip& arm2 = planform.strips()[1];
  EXPECT_LT((arm1.root_body - Eigen::Vector3d(-b - l, -(b + l / 2), 0)).norm(), kRoundoff);
  EXPECT_LT((arm1.span_body - Eigen::Vector3d::UnitX()).norm(), kRoundoff);
  EXPECT_LT((arm1.chord_body - Eigen::Vector3d::UnitY()).norm(), kRoundoff);
  EXPECT_NEAR(arm1.length, big_l + l, kRoundoff);
  EXPECT_LT((arm2.root_body - Eigen::Vector3d(-(b + l / 2), -b, 0)).norm(), kRoundoff);
  EXPECT_LT((arm2.span_body - Eigen::Vector3d::UnitY()).norm(), kRoundoff);
  EXPECT_LT((arm2.chord_body + Eigen::Vector3d::UnitX()).norm(), kRoundoff);
  EXPECT_NEAR(arm2.length, big_l, kRoundoff);
}

// Mitred joints count every piece of the planform once: the areas have closed forms.
TEST(Planform, MitredBuiltInShapesHaveTheirExactAreas) {
  const double big_l = 0.30, c = 0.05;
  for (double fold_deg : {60.0, 90.0, 120.0, 150.0}) {
    BoomerangShape v = Shape(PlanformKind::kVShape, big_l, c);
    v.fold_angle = DegreesToRadians(fold_deg);
    // The outer corner added behind each root equals the inner one cut off: L c per arm.
    EXPECT_NEAR(Planform(v).area(), 2 * big_l * c, kRoundoff) << fold_deg;
  }
  // Four strips from the centre overlap in a c x c square.
  EXPECT_NEAR(Planform(Shape(PlanformKind::kCross, big_l, c)).area(), 4 * big_l * c - c * c,
              kRoundoff);
  // Three strips: each loses the two triangles beyond its +-60 deg mitres, c^2 / (8 sqrt 3) each.
  EXPECT_NEAR(Planform(Shape(PlanformKind::kTriBlade, big_l, c)).area(),
              3 * big_l * c - std::sqrt(3.0) * c * c / 4, kRoundoff);
  // An arm of the "arms" planform is a trapezoid.
  BoomerangShape tapered = Shape(PlanformKind::kArms);
  tapered.arms = {{{0.1, 0.2}, 0.7, big_l, c, 0.03, 0.0, 0.0}};
  EXPECT_NEAR(Planform(tapered).area(), big_l * (c + 0.03) / 2, kRoundoff);
}

// Textbook moments of the triangle (0,0), (a,0), (0,b).
TEST(Planform, PolygonMomentsMatchTheTriangleFormulas) {
  const double a = 0.7, b = 0.3;
  for (bool clockwise : {false, true}) {
    ArmPolygon triangle = {{0, 0}, {a, 0}, {0, b}};
    if (clockwise) std::swap(triangle[1], triangle[2]);
    const PolygonMoments m = IntegratePolygon(triangle);
    EXPECT_NEAR(m.area, a * b / 2, kRoundoff);
    EXPECT_NEAR(m.u, a * a * b / 6, kRoundoff);
    EXPECT_NEAR(m.v, a * b * b / 6, kRoundoff);
    EXPECT_NEAR(m.uu, a * a * a * b / 12, kRoundoff);
    EXPECT_NEAR(m.vv, a * b * b * b / 12, kRoundoff);
    EXPECT_NEAR(m.uv, a * a * b * b / 24, kRoundoff);
  }
  // Clipping the unit square along its diagonal leaves half of it.
  const ArmPolygon square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const ArmPolygon half = ClipPolygon(square, {0, 0}, Eigen::Vector2d(1, -1).normalized());
  EXPECT_NEAR(IntegratePolygon(half).area, 0.5, kRoundoff);
}

TEST(Planform, MeasuredMassAndInertiaOverrideTheIntegration) {
  BoomerangShape shape = Shape(PlanformKind::kVShape);
  const Planform integrated(shape);
  shape.mass = 2.0 * integrated.mass();
  const Planform heavier(shape);
  // A uniform plate of twice the mass has twice the inertia about the same G.
  EXPECT_LT((heavier.inertia_body() - 2.0 * integrated.inertia_body()).norm(),
            kRoundoff * integrated.inertia_body().norm());
  const Eigen::Matrix3d measured = Eigen::Vector3d(1e-3, 2e-3, 2.9e-3).asDiagonal();
  shape.inertia = measured;
  EXPECT_EQ(Planform(shape).inertia_body(), measured);
  // Each principal moment is at most the sum of the other two for any rigid body.
  shape.inertia = Eigen::Vector3d(1e-3, 1e-3, 3e-3).asDiagonal();
  std::string error;
  EXPECT_FALSE(Planform::IsValid(shape, &error));
  EXPECT_NE(error.find("rigid body"), std::string::npos) << error;
}

// The left-handed boomerang is the mirror image y -> -y: its strips are the mirrored ones, its
// leading edges face the other way round the spin axis, and I_xy, I_yz change sign.
TEST(Planform, LeftHandedIsTheMirrorImage) {
  BoomerangShape shape = Shape(PlanformKind::kArms);
  // The second arm starts 6 cm out along its direction, clear of the first (arms may not
  // overlap).
  shape.arms = {
      {{0.0, 0.0}, DegreesToRadians(-50.0), 0.30, 0.05, 0.04, DegreesToRadians(3), 0.0},
      {0.06 * Eigen::Vector2d(std::cos(DegreesToRadians(70.0)), std::sin(DegreesToRadians(70.0))),
       DegreesToRadians(70.0), 0.25, 0.05, 0.03, 0.0, DegreesToRadians(2)}};
  const Planform right(shape);
  shape.handedness = Handedness::kLeft;
  const Planform left(shape);
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
  EXPECT_LT((left.inertia_body() - mirror * right.inertia_body() * mirror).norm(),
            kRoundoff * right.inertia_body().norm());
  EXPECT_EQ(left.spin_sign(), -1.0);
  // A measured inertia is the described (right-handed) shape's: the left hand mirrors it too.
  shape.inertia = right.inertia_body();
  shape.handedness = Handedness::kRight;
  const Planform measured_right(shape);
  shape.handedness = Handedness::kLeft;
  const Planform measured_left(shape);
  EXPECT_EQ(measured_right.inertia_body(), right.inertia_body());
  EXPECT_LT((measured_left.inertia_body() - left.inertia_body()).norm(),
            kRoundoff * right.inertia_body().norm());
  for (std::size_t k = 0; k < 2; ++k) {
    const AeroStrip& r = right.strips()[k];
    const AeroStrip& l = left.strips()[k];
    EXPECT_LT((l.root_body - mirror * r.root_body).norm(), kRoundoff);
    EXPECT_LT((l.span_body - mirror * r.span_body).norm(), kRoundoff);
    EXPECT_LT((l.chord_body - mirror * r.chord_body).norm(), kRoundoff);
    EXPECT_LT((l.normal_body - mirror * r.normal_body).norm(), kRoundoff);
    // Right-handed: chord x normal = span; the mirror reverses cross products.
    EXPECT_LT((r.chord_body.cross(r.normal_body) - r.span_body).norm(), kRoundoff);
    EXPECT_LT((l.chord_body.cross(l.normal_body) + l.span_body).norm(), kRoundoff);
  }
}

// Coning lifts the tips towards the upper face: G rises out of the plane and the body is no
// longer a flat plate (I_zz < I_xx + I_yy by twice the mass-weighted square height).
TEST(Planform, ConingLiftsTheCentreOfGravity) {
  BoomerangShape shape = Shape(PlanformKind::kTriBlade);
  shape.coning = DegreesToRadians(5.0);
  const Planform coned(shape);
  EXPECT_GT(coned.centre_of_gravity_planform().z(), 0.0);
  const Eigen::Matrix3d& i = coned.inertia_body();
  EXPECT_LT(i(2, 2), i(0, 0) + i(1, 1));
  shape.coning = 0.0;
  const Planform flat_planform(shape);
  const Eigen::Matrix3d& flat = flat_planform.inertia_body();
  EXPECT_NEAR(flat(2, 2), flat(0, 0) + flat(1, 1), kRoundoff * flat(2, 2));
  // Three-fold symmetry makes the in-plane inertia isotropic.
  EXPECT_NEAR(flat(0, 0), flat(1, 1), kRoundoff * flat(2, 2));
  EXPECT_NEAR(flat(0, 1), 0.0, kRoundoff * flat(2, 2));
}

TEST(Planform, RejectsShapesThatCannotBeBuilt) {
  std::string error;
  BoomerangShape s = Shape(PlanformKind::kVShape);
  s.fold_angle = DegreesToRadians(20.0);
  EXPECT_FALSE(Planform::IsValid(s, &error));
  EXPECT_NE(error.find("fold_angle"), std::string::npos) << error;
  s = Shape(PlanformKind::kArms);
  EXPECT_FALSE(Planform::IsValid(s, &error));  // no arms
  s.arms = {ArmSpec{}};
  s.arms[0].root_chord = 0.5;  // wider than long
  EXPECT_FALSE(Planform::IsValid(s, &error));
  EXPECT_THROW(Planform{s}, std::invalid_argument);
  s = BoomerangShape{};
  s.coning = 0.1;  // the paper's two-wing boomerang is flat
  EXPECT_FALSE(Planform::IsValid(s, &error));
}

}  // namespace
}  // namespace boomerang

namespace boomerang {
namespace {

// Values each in range can still make a body that cannot fly (issue 27): lighter than any sheet,
// or turning with next to no inertia. CanFly (flight/simulation.h) refuses both, naming the keys,
// and passes every real boomerang: the paper's, a V and a tri-blade at their typical figures.
TEST(CanFly, RefusesWhatIsLighterThanAnySheetOrHasNoInertia) {
  BoomerangShape shape;  // the paper's two-wing boomerang, 109 g
  std::string error;
  EXPECT_TRUE(CanFly(shape, &error)) << error;
  shape.areal_density = 0.5 * kMinArealDensity;
  EXPECT_FALSE(CanFly(shape, &error));
  EXPECT_NE(error.find("boomerang.areal_density"), std::string::npos) << error;
  shape.areal_density = kMinArealDensity;
  EXPECT_TRUE(CanFly(shape, &error)) << error;

  BoomerangShape measured;
  measured.inertia = Eigen::Matrix3d(Eigen::Vector3d(1e-300, 1e-300, 1e-300).asDiagonal());
  EXPECT_FALSE(CanFly(measured, &error));
  EXPECT_NE(error.find("boomerang.inertia_diagonal"), std::string::npos) << error;
  const Planform planform(BoomerangShape{});
  const double floor = planform.mass() * std::pow(kMinGyrationFraction * planform.tip_radius(), 2);
  measured.inertia = Eigen::Matrix3d(Eigen::Vector3d(1.01, 1.01, 2.0).asDiagonal()) * floor;
  EXPECT_TRUE(CanFly(measured, &error)) << error;
  measured.inertia = Eigen::Matrix3d(Eigen::Vector3d(0.99, 0.99, 1.98).asDiagonal()) * floor;
  EXPECT_FALSE(CanFly(measured, &error));

  for (PlanformKind kind : {PlanformKind::kVShape, PlanformKind::kTriBlade, PlanformKind::kCross}) {
    BoomerangShape built;
    built.planform = kind;
    built.arm_length = 0.15;
    built.arm_width = 0.04;
    built.areal_density = 0.5;
    EXPECT_TRUE(CanFly(built, &error)) << error;
  }
}

}  // namespace
}  // namespace boomerang
