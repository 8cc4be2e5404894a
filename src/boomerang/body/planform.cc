#include "boomerang/body/planform.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "boomerang/body/two_wing_geometry.h"
#include "boomerang/core/units.h"

namespace boomerang {
namespace {

// A half-plane n . (p - point) >= 0 in planform coordinates that an arm is cut to: the mitre
// lines where neighbouring arms meet, so that no part of the planform is counted twice.
struct ClipLine {
  Eigen::Vector2d point;
  Eigen::Vector2d inward_normal;
};

struct ArmLayout {
  ArmSpec arm;
  double back_extension = 0.0;  // How far behind its root the arm's polygon starts [m] (a mitre
                                // can reach behind the root on the outer side of an elbow).
  std::vector<ClipLine> clips;
};

Eigen::Vector2d Direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

// The normal of the line through the origin at angle `line`, on the side of angle `inside`.
ClipLine MitreThroughOrigin(double line, double inside) {
  Eigen::Vector2d normal(-std::sin(line), std::cos(line));
  if (normal.dot(Direction(inside)) < 0.0) normal = -normal;
  return {Eigen::Vector2d::Zero(), normal};
}

ArmSpec BuiltInArm(const BoomerangShape& s, const Eigen::Vector2d& root, double direction,
                   double length) {
  ArmSpec arm;
  arm.root = root;
  arm.direction = direction;
  arm.length = length;
  arm.root_chord = s.arm_width;
  arm.tip_chord = s.tip_chord.value_or(s.arm_width);
  arm.coning = s.coning;
  arm.pitch = s.arm_pitch;
  return arm;
}

// Arms of n-fold star planforms (tri_blade, cross): each arm is cut to its wedge between the
// bisectors with its neighbours.
std::vector<ArmLayout> Star(const BoomerangShape& s, int arm_count) {
  std::vector<ArmLayout> layouts;
  const double spacing = 2.0 * kPi / arm_count;
  for (int k = 0; k < arm_count; ++k) {
    const double direction = k * spacing;
    ArmLayout layout{BuiltInArm(s, Eigen::Vector2d::Zero(), direction, s.arm_length), 0.0, {}};
    layout.clips.push_back(MitreThroughOrigin(direction + 0.5 * spacing, direction));
    layout.clips.push_back(MitreThroughOrigin(direction - 0.5 * spacing, direction));
    layouts.push_back(layout);
  }
  return layouts;
}

std::vector<ArmLayout> Layout(const BoomerangShape& s) {
  const double l = s.arm_width;
  switch (s.planform) {
    case PlanformKind::kTwoWing: {
      // model.md §6: arm 1 carries the elbow square, arm 2 starts above it; both on their
      // mid-chord lines. Planform coordinates: the elbow's outer corner at the origin.
      ArmSpec arm1 = BuiltInArm(s, {0.0, 0.5 * l}, 0.0, s.arm_length + l);
      ArmSpec arm2 = BuiltInArm(s, {0.5 * l, l}, 0.5 * kPi, s.arm_length);
      arm1.tip_chord = arm2.tip_chord = l;
      return {{arm1, 0.0, {}}, {arm2, 0.0, {}}};
    }
    case PlanformKind::kVShape: {
      // The arms open symmetrically about +x from the elbow at the origin; the mitre is the
      // bisector (the x axis). The outer corner lies (l/2) cot(F/2) behind each root.
      const double half = 0.5 * s.fold_angle;
      const double back = 0.5 * l / std::tan(half);
      ArmLayout arm1{BuiltInArm(s, Eigen::Vector2d::Zero(), -half, s.arm_length),
                     back,
                     {{Eigen::Vector2d::Zero(), Eigen::Vector2d(0.0, -1.0)}}};
      ArmLayout arm2{BuiltInArm(s, Eigen::Vector2d::Zero(), half, s.arm_length),
                     back,
                     {{Eigen::Vector2d::Zero(), Eigen::Vector2d(0.0, 1.0)}}};
      return {arm1, arm2};
    }
    case PlanformKind::kTriBlade:
      return Star(s, 3);
    case PlanformKind::kCross:
      return Star(s, 4);
    case PlanformKind::kArms: {
      std::vector<ArmLayout> layouts;
      for (const ArmSpec& arm : s.arms) layouts.push_back({arm, 0.0, {}});
      return layouts;
    }
  }
  return {};
}

// The left-handed boomerang is the mirror image y -> -y of the right-handed description.
void Mirror(ArmLayout* layout) {
  layout->arm.root.y() = -layout->arm.root.y();
  layout->arm.direction = -layout->arm.direction;
  for (ClipLine& clip : layout->clips) {
    clip.point.y() = -clip.point.y();
    clip.inward_normal.y() = -clip.inward_normal.y();
  }
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

// An arm's trapezoid in planform coordinates, anticlockwise (coning ignored: it tilts the arm out
// of the plane but moves nothing near the root, where arms meet).
ArmPolygon ArmTrapezoid(const ArmSpec& a) {
  const Eigen::Vector2d d = Direction(a.direction);
  const Eigen::Vector2d n(-d.y(), d.x());
  const Eigen::Vector2d tip = a.root + a.length * d;
  return {a.root - 0.5 * a.root_chord * n, tip - 0.5 * a.tip_chord * n, tip + 0.5 * a.tip_chord * n,
          a.root + 0.5 * a.root_chord * n};
}

// The area two convex anticlockwise polygons share: one clipped by every edge of the other.
double OverlapArea(const ArmPolygon& a, const ArmPolygon& b) {
  ArmPolygon inside = a;
  for (std::size_t i = 0; i < b.size() && !inside.empty(); ++i) {
    const Eigen::Vector2d edge = b[(i + 1) % b.size()] - b[i];
    inside = ClipPolygon(inside, b[i], Eigen::Vector2d(-edge.y(), edge.x()));
  }
  return inside.size() < 3 ? 0.0 : IntegratePolygon(inside).area;
}

// Arms of shape = "arms" that share more than this fraction of the smaller one's area overlap:
// the shared part would count twice in the mass, the inertia and the lift. Arms that only touch
// (the documented way to join them) share nothing but rounding.
constexpr double kMaxArmOverlapFraction = 1e-3;

}  // namespace

std::string_view ToString(PlanformKind kind) {
  switch (kind) {
    case PlanformKind::kTwoWing:
      return "two_wing";
    case PlanformKind::kVShape:
      return "v_shape";
    case PlanformKind::kTriBlade:
      return "tri_blade";
    case PlanformKind::kCross:
      return "cross";
    case PlanformKind::kArms:
      return "arms";
  }
  return "";
}

std::string_view PlanformWords(PlanformKind kind) {
  switch (kind) {
    case PlanformKind::kTwoWing:
      return "two-wing";
    case PlanformKind::kVShape:
      return "V-shaped";
    case PlanformKind::kTriBlade:
      return "three-bladed";
    case PlanformKind::kCross:
      return "four-bladed";
    case PlanformKind::kArms:
      return "custom";
  }
  return "";
}

PolygonMoments IntegratePolygon(const ArmPolygon& polygon) {
  PolygonMoments m;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % n];
    const double cross = p.x() * q.y() - q.x() * p.y();
    m.area += cross / 2.0;
    m.u += (p.x() + q.x()) * cross / 6.0;
    m.v += (p.y() + q.y()) * cross / 6.0;
    m.uu += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cross / 12.0;
    m.vv += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cross / 12.0;
    m.uv +=
        (p.x() * q.y() + 2.0 * p.x() * p.y() + 2.0 * q.x() * q.y() + q.x() * p.y()) * cross / 24.0;
  }
  if (m.area < 0.0) {  // clockwise: every moment changes sign with the orientation.
    m = {-m.area, -m.u, -m.v, -m.uu, -m.uv, -m.vv};
  }
  return m;
}

ArmPolygon ClipPolygon(const ArmPolygon& polygon, const Eigen::Vector2d& point,
                       const Eigen::Vector2d& inward_normal) {
  ArmPolygon out;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % n];
    const double dp = inward_normal.dot(p - point);
    const double dq = inward_normal.dot(q - point);
    if (dp >= 0.0) out.push_back(p);
    if ((dp >= 0.0) != (dq >= 0.0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
  }
  return out;
}

bool Planform::IsValid(const BoomerangShape& s, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (s.planform == PlanformKind::kTwoWing) {
    if (!TwoWingGeometry::IsValid(s, error)) return false;
    if (s.coning != 0.0 || s.arm_pitch != 0.0 || s.tip_chord) {
      return fail(
          "the two_wing planform is the paper's flat, untapered boomerang: coning, arm pitch and "
          "tip chord need another planform (e.g. \"v_shape\" or \"arms\")");
    }
  } else if (s.planform != PlanformKind::kArms) {
    if (!Positive(s.arm_length) || !Positive(s.arm_width) || !Positive(s.areal_density)) {
      return fail(fmt::format(
          "arm_length ({} m), arm_width ({} m) and areal_density ({} kg/m^2) must be positive",
          s.arm_length, s.arm_width, s.areal_density));
    }
    if (s.arm_width >= s.arm_length) {
      return fail(fmt::format("arm_width {} m must be smaller than arm_length {} m", s.arm_width,
                              s.arm_length));
    }
    if (s.tip_chord && (!Positive(*s.tip_chord) || *s.tip_chord >= s.arm_length)) {
      return fail(fmt::format("tip_chord {} m must be positive and smaller than arm_length {} m",
                              *s.tip_chord, s.arm_length));
    }
  }
  if (s.planform == PlanformKind::kVShape &&
      !(s.fold_angle >= DegreesToRadians(45.0) && s.fold_angle <= DegreesToRadians(170.0))) {
    return fail(
        fmt::format("fold_angle {} deg must be in [45, 170] deg", RadiansToDegrees(s.fold_angle)));
  }
  if (!(std::abs(s.coning) <= DegreesToRadians(45.0)) ||
      !(std::abs(s.arm_pitch) <= DegreesToRadians(45.0))) {
    return fail("coning and arm pitch must be within [-45, 45] deg");
  }
  if (s.planform == PlanformKind::kArms) {
    if (s.arms.empty() || s.arms.size() > 16) return fail("a planform needs 1 to 16 arms");
    if (!Positive(s.areal_density)) return fail("areal_density must be positive");
    for (std::size_t i = 0; i < s.arms.size(); ++i) {
      const ArmSpec& a = s.arms[i];
      if (!a.root.allFinite() || !std::isfinite(a.direction) || !Positive(a.length) ||
          !Positive(a.root_chord) || !Positive(a.tip_chord) || a.root_chord >= a.length ||
          a.tip_chord >= a.length) {
        return fail(fmt::format(
            "arm {}: root and direction must be finite, length positive, and both chords "
            "positive and smaller than the length",
            i + 1));
      }
      if (!(std::abs(a.coning) <= DegreesToRadians(45.0)) ||
          !(std::abs(a.pitch) <= DegreesToRadians(45.0))) {
        return fail(fmt::format("arm {}: coning and pitch must be within [-45, 45] deg", i + 1));
      }
    }
    for (std::size_t i = 0; i < s.arms.size(); ++i) {
      const ArmPolygon first = ArmTrapezoid(s.arms[i]);
      for (std::size_t j = i + 1; j < s.arms.size(); ++j) {
        const ArmPolygon second = ArmTrapezoid(s.arms[j]);
        const double shared = OverlapArea(first, second);
        const double smaller =
            std::min(IntegratePolygon(first).area, IntegratePolygon(second).area);
        if (shared > kMaxArmOverlapFraction * smaller) {
          return fail(fmt::format(
              "arms {} and {} overlap over {:.3g} cm^2 ({:.1f} % of the smaller): that part would "
              "count twice in the mass, the inertia and the lift. Start one arm on the other's "
              "edge (docs/problem-files.md, [[boomerang.arms]]) or use a built-in shape "
              "(v_shape, tri_blade, cross), which mitres its arms",
              i + 1, j + 1, shared * 1e4, 100.0 * shared / smaller));
        }
      }
    }
  }
  if (s.mass && !Positive(*s.mass)) return fail("mass must be positive and finite");
  if (s.inertia && !IsRigidBodyInertia(*s.inertia, error)) return false;
  return true;
}

bool Planform::IsRigidBodyInertia(const Eigen::Matrix3d& i, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!i.allFinite() || (i - i.transpose()).norm() > 1e-12 * i.norm()) {
    return fail("the inertia must be finite and symmetric");
  }
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues();
  // A rigid body's principal moments are positive and each is at most the sum of the others.
  if (!(p(0) > 0.0) || p(2) > (p(0) + p(1)) * (1.0 + 1e-9)) {
    return fail(fmt::format(
        "the inertia is not that of a rigid body: principal moments {:.6g}, {:.6g}, {:.6g} "
        "kg m^2 must be positive and each at most the sum of the other two",
        p(0), p(1), p(2)));
  }
  return true;
}

Planform::Planform(const BoomerangShape& shape) {
  std::string error;
  if (!IsValid(shape, &error)) throw std::invalid_argument("Planform: " + error);
  spin_sign_ = shape.handedness == Handedness::kRight ? 1.0 : -1.0;
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();

  // First pass: each arm's polygon moments, mapped to 3-D planform coordinates, per unit density.
  double area = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // ∫ r dA
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // ∫ r r^T dA
  std::vector<AeroStrip> strips;
  for (ArmLayout layout : Layout(shape)) {
    if (shape.handedness == Handedness::kLeft) Mirror(&layout);
    const ArmSpec& arm = layout.arm;
    const Eigen::Vector2d a2 = Direction(arm.direction);
    // The leading edge faces z x a for a right-handed arm, -z x a for a left-handed one.
    const Eigen::Vector2d c2 = spin_sign_ * Eigen::Vector2d(-a2.y(), a2.x());
    const double back = layout.back_extension;
    ArmPolygon polygon = {{-back, -0.5 * arm.root_chord},     {0.0, -0.5 * arm.root_chord},
                          {arm.length, -0.5 * arm.tip_chord}, {arm.length, 0.5 * arm.tip_chord},
                          {0.0, 0.5 * arm.root_chord},        {-back, 0.5 * arm.root_chord}};
    for (const ClipLine& clip : layout.clips) {
      const Eigen::Vector2d d = clip.point - arm.root;
      polygon = ClipPolygon(polygon, {d.dot(a2), d.dot(c2)},
                            {clip.inward_normal.dot(a2), clip.inward_normal.dot(c2)});
    }
    const PolygonMoments m = IntegratePolygon(polygon);

    // Coning turns the arm about its root chord line, tip towards +z; pitch then turns the chord
    // about the span line, leading edge up.
    const Eigen::Vector3d a0(a2.x(), a2.y(), 0.0), c0(c2.x(), c2.y(), 0.0);
    const Eigen::Vector3d span = std::cos(arm.coning) * a0 + std::sin(arm.coning) * z;
    const Eigen::Vector3d normal_coned = std::cos(arm.coning) * z - std::sin(arm.coning) * a0;
    const Eigen::Vector3d chord = std::cos(arm.pitch) * c0 + std::sin(arm.pitch) * normal_coned;
    const Eigen::Vector3d normal = std::cos(arm.pitch) * normal_coned - std::sin(arm.pitch) * c0;
    const Eigen::Vector3d root(arm.root.x(), arm.root.y(), 0.0);

    // r = root + u span + v chord over the polygon.
    const Eigen::Vector3d moment = m.u * span + m.v * chord;
    area += m.area;
    first += m.area * root + moment;
    second += m.area * root * root.transpose() + root * moment.transpose() +
              moment * root.transpose() + m.uu * span * span.transpose() +
              m.vv * chord * chord.transpose() +
              m.uv * (span * chord.transpose() + chord * span.transpose());
    strips.push_back({root, span, chord, normal, arm.length, arm.root_chord, arm.tip_chord});
  }

  area_ = area;
  const double density = shape.mass ? *shape.mass / area : shape.areal_density;
  mass_ = density * area;
  cg_planform_ = first / area;
  const Eigen::Matrix3d second_about_g =
      density * (second - area * cg_planform_ * cg_planform_.transpose());
  // A measured inertia is given for the shape as described; the left-handed boomerang is its
  // mirror image y -> -y, whose inertia is M I M with M = diag(1, -1, 1).
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1.0, spin_sign_, 1.0).asDiagonal();
  inertia_body_ =
      shape.inertia
          ? Eigen::Matrix3d(mirror * *shape.inertia * mirror)
          : Eigen::Matrix3d(second_about_g.trace() * Eigen::Matrix3d::Identity() - second_about_g);
  for (AeroStrip& strip : strips) {
    strip.root_body -= cg_planform_;
    tip_radius_ = std::max(tip_radius_, (strip.root_body + strip.length * strip.span_body).norm());
  }
  strips_ = std::move(strips);
}

}  // namespace boomerang
