// The continuation engine on curves whose answers are known: a circle and an ellipse in the
// plane, a circle in space (a sphere cut by a plane), the fold x = y^3 - y (it turns back in x
// twice), a curve whose domain ends, and two lines crossing (a branch point). Every bound is the
// method's: the corrector's tolerance, the step limits, and the largest turn between tangents.
#include "boomerang/core/curve_continuation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <numbers>

namespace boomerang::internal {
namespace {

// F and F' given as lambdas; margins as a function of x (none by default); `domain` (may be
// empty) says where F can be evaluated.
class LambdaCurve final : public CurveFunction {
 public:
  using Values = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
  using Jacobian = std::function<Eigen::MatrixXd(const Eigen::VectorXd&)>;
  LambdaCurve(int n, Values f, Jacobian j, Values margins = {},
              std::function<bool(const Eigen::VectorXd&)> domain = {})
      : n_(n),
        f_(std::move(f)),
        j_(std::move(j)),
        margins_(std::move(margins)),
        domain_(std::move(domain)) {}
  int dimension() const override { return n_; }
  int num_margins() const override {
    return margins_ ? static_cast<int>(margins_(Eigen::VectorXd::Zero(n_)).size()) : 0;
  }
  CurveEvaluation Evaluate(const Eigen::VectorXd& x, bool with_jacobian) const override {
    CurveEvaluation e;
    if (domain_ && !domain_(x)) return e;
    e.ok = true;
    e.f = f_(x);
    if (with_jacobian) e.jacobian = j_(x);
    if (margins_) e.margins = margins_(x);
    return e;
  }

 private:
  int n_;
  Values f_;
  Jacobian j_;
  Values margins_;
  std::function<bool(const Eigen::VectorXd&)> domain_;
};

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(v.size());
  int i = 0;
  for (double d : v) x(i++) = d;
  return x;
}

// x^2 / a^2 + y^2 / b^2 = 1.
LambdaCurve Ellipse(double a, double b = 1.0) {
  return LambdaCurve(
      2,
      [a, b](const Eigen::VectorXd& x) {
        return Vec({x(0) * x(0) / (a * a) + x(1) * x(1) / (b * b) - 1});
      },
      [a, b](const Eigen::VectorXd& x) {
        Eigen::MatrixXd j(1, 2);
        j << 2 * x(0) / (a * a), 2 * x(1) / (b * b);
        return j;
      });
}

// x = y^3 - y, inside |y| <= 1.5 (two margins).
LambdaCurve Fold() {
  return LambdaCurve(
      2, [](const Eigen::VectorXd& x) { return Vec({x(0) - (x(1) * x(1) * x(1) - x(1))}); },
      [](const Eigen::VectorXd& x) {
        Eigen::MatrixXd j(1, 2);
        j << 1.0, -(3 * x(1) * x(1) - 1);
        return j;
      },
      [](const Eigen::VectorXd& x) {
        return Vec({x(1) + 1.5, 1.5 - x(1)});
      });
}

ContinuationOptions Options() {
  ContinuationOptions o;
  o.tolerance = 1e-10;
  return o;
}

CurvePoint Start(const CurveFunction& f, const Eigen::VectorXd& x0, const ContinuationOptions& o) {
  CurvePoint p;
  long evaluations = 0;
  EXPECT_TRUE(CorrectOntoCurve(f, x0, o, &p, &evaluations));
  return p;
}

double DistanceToPolyline(const Eigen::VectorXd& x, const std::vector<CurvePoint>& line) {
  double best = (x - line.front().x).norm();
  for (size_t k = 0; k + 1 < line.size(); ++k) {
    const Eigen::VectorXd d = line[k + 1].x - line[k].x;
    const double u = std::clamp((x - line[k].x).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (x - line[k].x - u * d).norm());
  }
  return best;
}

double LongestChord(const std::vector<CurvePoint>& points) {
  double longest = 0.0;
  for (size_t k = 0; k + 1 < points.size(); ++k) {
    longest = std::max(longest, (points[k + 1].x - points[k].x).norm());
  }
  return longest;
}

// How far a smooth arc can stray from the chord between two points whose tangents differ by at
// most max_turn: (chord / 2) tan(turn / 4) for an arc of constant curvature, doubled for curvature
// that varies over the step.
double ChordDeviationBound(double chord, double max_turn) { return chord * std::tan(max_turn / 4); }

TEST(CurveContinuation, DefaultOptionsAreValidAndBadOnesAreNamed) {
  std::string error;
  EXPECT_TRUE(ContinuationOptions().IsValid(&error)) << error;
  ContinuationOptions o;
  o.min_step = 0.1;  // above initial_step
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("min_step"), std::string::npos) << error;
  o = ContinuationOptions();
  o.max_turn = 2.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_turn"), std::string::npos) << error;
  const LambdaCurve circle = Ellipse(1.0);
  const CurvePoint start = Start(circle, Vec({1.0, 0.0}), Options());
  EXPECT_THROW(TraceCurve(circle, start, 0, Options()), std::invalid_argument);
  EXPECT_THROW(TraceCurve(circle, start, 1, o), std::invalid_argument);
}

// Minimum-norm Newton moves along the gradient, which for a circle is the radius: it lands on
// the nearest point, and the tangent is oriented so that det [F'; t] > 0.
TEST(CurveContinuation, CorrectionOntoTheCurveLandsOnTheNearestPoint) {
  const LambdaCurve circle = Ellipse(1.0);
  const Eigen::VectorXd x0 = Vec({2.0, 0.3});
  const CurvePoint p = Start(circle, x0, Options());
  EXPECT_LE(std::abs(p.f(0)), Options().tolerance);
  EXPECT_LE((p.x - x0.normalized()).norm(), Options().tolerance);
  EXPECT_GT(p.determinant, 0.0);
  // The tangent is a column of JacobiSVD's V, a product of a few plane rotations: unit to a few
  // eps, within 1e-14 = 45 eps.
  EXPECT_NEAR(p.tangent.norm(), 1.0, 1e-14);
  EXPECT_NEAR(p.tangent.dot(p.x), 0.0, 1e-12);
}

// The whole circle, once: it closes on its start; every point is on it within the tolerance;
// the chords' sum is the circumference less the chord deficit (at most s turn^2 / 24 a step);
// x and y each turn back twice, at +-1.
TEST(CurveContinuation, ACircleClosesOnItsStartWithTwoTurningPointsPerCoordinate) {
  const ContinuationOptions o = Options();
  const LambdaCurve circle = Ellipse(1.0);
  const CurveTrace trace = TraceCurve(circle, Start(circle, Vec({0.6, 0.8}), o), 1, o);
  ASSERT_EQ(trace.end, CurveEnd::kClosedLoop) << ToString(trace.end);
  for (const CurvePoint& p : trace.points) {
    EXPECT_LE(std::abs(p.x.norm() - 1.0), o.tolerance);
  }
  const double length =
      trace.points.back().arclength + (trace.points.front().x - trace.points.back().x).norm();
  const double circumference = 2 * std::numbers::pi;
  EXPECT_LE(length, circumference);
  EXPECT_GE(length, circumference * (1 - o.max_turn * o.max_turn / 24));
  ASSERT_EQ(trace.turning_points.size(), 4u);
  for (const CurveTurningPoint& t : trace.turning_points) {
    const double value = t.x(t.coordinate);
    // The Hermite interpolant's error with the chord for the arclength: third order in the step.
    EXPECT_NEAR(std::abs(value), 1.0, std::pow(o.max_step, 3)) << t.coordinate;
    EXPECT_EQ(t.maximum, value > 0);
  }
  EXPECT_TRUE(trace.branch_points.empty());
}

// A circle in space: the sphere |x| = 1 cut by the plane x + y + z = c. Its centre is
// (c/3)(1, 1, 1) and its radius r = sqrt(1 - c^2 / 3); each coordinate ranges over
// c/3 +- r sqrt(2/3).
TEST(CurveContinuation, ASphereCutByAPlaneIsACircleWithItsExtremesInEachCoordinate) {
  const double c = 0.5;
  const LambdaCurve curve(
      3,
      [c](const Eigen::VectorXd& x) {
        return Vec({x.squaredNorm() - 1, x.sum() - c});
      },
      [](const Eigen::VectorXd& x) {
        Eigen::MatrixXd j(2, 3);
        j.row(0) = 2 * x.transpose();
        j.row(1).setOnes();
        return j;
      });
  const ContinuationOptions o = Options();
  const CurveTrace trace = TraceCurve(curve, Start(curve, Vec({0.9, -0.3, 0.1}), o), 1, o);
  ASSERT_EQ(trace.end, CurveEnd::kClosedLoop) << ToString(trace.end);
  const double r = std::sqrt(1 - c * c / 3);
  ASSERT_EQ(trace.turning_points.size(), 6u);
  for (const CurveTurningPoint& t : trace.turning_points) {
    const double expected = c / 3 + (t.maximum ? 1 : -1) * r * std::sqrt(2.0 / 3.0);
    // As on the plane circle: the Hermite interpolant's error, third order in the step.
    EXPECT_NEAR(t.x(t.coordinate), expected, std::pow(o.max_step, 3)) << t.coordinate;
  }
}

// Step control on an ellipse 10:1, curvature b / a^2 = 0.05 on its flat sides and a / b^2 = 50 at
// its ends: the tangent never turns by more than max_turn from one point to the next, the step
// grows to max_step on the flat sides and shrinks below max_turn / 50 = 0.005 at the ends.
TEST(CurveContinuation, TheStepAdaptsToTheCurvatureAndTheTangentNeverTurnsTooFar) {
  ContinuationOptions o = Options();
  o.max_points = 2000;
  const LambdaCurve ellipse = Ellipse(2.0, 0.2);
  const CurveTrace trace = TraceCurve(ellipse, Start(ellipse, Vec({0.3, 0.2}), o), 1, o);
  ASSERT_EQ(trace.end, CurveEnd::kClosedLoop) << ToString(trace.end);
  double shortest = o.max_step, longest = 0.0;
  for (size_t k = 0; k + 1 < trace.points.size(); ++k) {
    const double turn =
        std::acos(std::clamp(trace.points[k].tangent.dot(trace.points[k + 1].tangent), -1.0, 1.0));
    EXPECT_LE(turn, o.max_turn) << k;
    const double chord = (trace.points[k + 1].x - trace.points[k].x).norm();
    shortest = std::min(shortest, chord);
    longest = std::max(longest, chord);
  }
  // A corrected point lies on the hyperplane h along the tangent, within h / 2 of the
  // prediction: a chord is within [h, h sqrt(5) / 2].
  EXPECT_GE(longest, o.max_step * (1 - 1e-9));
  EXPECT_LE(longest, o.max_step * std::sqrt(5.0) / 2);
  EXPECT_LT(shortest, o.max_turn / 50);
  EXPECT_EQ(trace.turning_points.size(), 4u);
}

// The fold x = y^3 - y turns back in x at y = +-1/sqrt(3): continuation passes both folds
// (they are reported, not stops) and ends on the margins |y| <= 1.5, located to within
// margin_tolerance.
TEST(CurveContinuation, PassesFoldsReportsThemAndEndsOnTheMargins) {
  const ContinuationOptions o = Options();
  const LambdaCurve fold = Fold();
  const CurvePoint start = Start(fold, Vec({0.0, 0.0}), o);
  const double fold_x = 2 / (3 * std::sqrt(3.0));
  for (const int direction : {1, -1}) {
    const CurveTrace trace = TraceCurve(fold, start, direction, o);
    ASSERT_EQ(trace.end, CurveEnd::kMargin) << ToString(trace.end);
    const CurvePoint& end = trace.points.back();
    EXPECT_LE(1.5 - std::abs(end.x(1)), o.margin_tolerance) << end.x.transpose();
    EXPECT_GE(1.5 - std::abs(end.x(1)), 0.0);
    EXPECT_EQ(trace.margin, end.x(1) > 0 ? 1 : 0);
    // From y = 0 to either end the curve passes one fold in x.
    ASSERT_EQ(trace.turning_points.size(), 1u);
    const CurveTurningPoint& t = trace.turning_points.front();
    EXPECT_EQ(t.coordinate, 0);
    // As on the circle: the Hermite interpolant's error, third order in the step.
    EXPECT_NEAR(std::abs(t.x(0)), fold_x, std::pow(o.max_step, 3));
    EXPECT_EQ(t.maximum, t.x(0) > 0);
    for (const CurvePoint& p : trace.points) EXPECT_LE(std::abs(p.f(0)), o.tolerance);
  }
}

// Forwards from the middle to one end, then backwards from that end to the other: the second
// trace covers the first, point for point within the chords' deviation bound plus the points'
// own distance from the curve (tolerance / smallest singular value).
TEST(CurveContinuation, ForwardsAndBackwardsVisitTheSameCurve) {
  const ContinuationOptions o = Options();
  const LambdaCurve fold = Fold();
  const CurveTrace forwards = TraceCurve(fold, Start(fold, Vec({0.1, 0.05}), o), 1, o);
  ASSERT_EQ(forwards.end, CurveEnd::kMargin);
  const CurveTrace backwards = TraceCurve(fold, forwards.points.back(), -1, o);
  ASSERT_EQ(backwards.end, CurveEnd::kMargin);
  EXPECT_NE(backwards.margin, forwards.margin);
  const double chord = std::max(LongestChord(forwards.points), LongestChord(backwards.points));
  for (const CurvePoint& p : forwards.points) {
    const double off_curve = 2 * o.tolerance / p.smallest_singular_value;
    EXPECT_LE(DistanceToPolyline(p.x, backwards.points),
              ChordDeviationBound(chord, o.max_turn) + off_curve)
        << p.x.transpose();
  }
  // And both meet the two folds at the same places.
  ASSERT_EQ(backwards.turning_points.size(), 2u);
  for (const CurveTurningPoint& t : forwards.turning_points) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const CurveTurningPoint& u : backwards.turning_points) {
      nearest = std::min(nearest, (t.x - u.x).norm());
    }
    // Each trace's fold is within max_step^3 of the true one in x (the test above); in y the
    // interpolant's third-order slope error is divided by x'' = 6 y = 3.5 there, so it is
    // smaller still: two traces' folds are within twice max_step^3 of each other.
    EXPECT_LE(nearest, 2 * std::pow(o.max_step, 3));
  }
}

// Where F cannot be evaluated (y < -0.5 on the unit circle) the step halves until it is below
// min_step: the last point is within two minimum steps of the edge of the domain.
TEST(CurveContinuation, TheStepControlGivesUpAtTheEdgeOfTheDomain) {
  const ContinuationOptions o = Options();
  const LambdaCurve circle(
      2, [](const Eigen::VectorXd& x) { return Vec({x.squaredNorm() - 1}); },
      [](const Eigen::VectorXd& x) {
        Eigen::MatrixXd j(1, 2);
        j << 2 * x(0), 2 * x(1);
        return j;
      },
      {}, [](const Eigen::VectorXd& x) { return x(1) >= -0.5; });
  const CurvePoint start = Start(circle, Vec({1.0, 0.0}), o);
  ASSERT_GT(start.tangent(1), 0.0);  // det [2 0; 0 t_y] = 2 t_y > 0
  const CurveTrace trace = TraceCurve(circle, start, -1, o);
  ASSERT_EQ(trace.end, CurveEnd::kStepControlFailed) << ToString(trace.end);
  const double y = trace.points.back().x(1);
  EXPECT_GE(y, -0.5);
  EXPECT_LE(y + 0.5, 2 * o.min_step);
  EXPECT_GT(trace.rejected_steps, 0);
}

// The same edge as a margin: the end is located on it.
TEST(CurveContinuation, AMarginEndsTheTraceOnItsBoundary) {
  const ContinuationOptions o = Options();
  const LambdaCurve circle(
      2, [](const Eigen::VectorXd& x) { return Vec({x.squaredNorm() - 1}); },
      [](const Eigen::VectorXd& x) {
        Eigen::MatrixXd j(1, 2);
        j << 2 * x(0), 2 * x(1);
        return j;
      },
      [](const Eigen::VectorXd& x) { return Vec({x(1) + 0.5}); });
  const CurveTrace trace = TraceCurve(circle, Start(circle, Vec({1.0, 0.0}), o), -1, o);
  ASSERT_EQ(trace.end, CurveEnd::kMargin) << ToString(trace.end);
  EXPECT_EQ(trace.margin, 0);
  const double y = trace.points.back().x(1);
  EXPECT_GE(y + 0.5, 0.0);
  EXPECT_LE(y + 0.5, o.margin_tolerance);
}

// Two lines crossing at the origin, F = x y: along the x axis F' = (0, x) loses rank at x = 0,
// where det [F'; t] = -x changes sign. Continuation passes it and reports it there.
TEST(CurveContinuation, ABranchPointIsReportedWhereTheDeterminantChangesSign) {
  ContinuationOptions o = Options();
  o.max_points = 60;
  const LambdaCurve cross(
      2, [](const Eigen::VectorXd& x) { return Vec({x(0) * x(1)}); },
      [](const Eigen::VectorXd& x) {
        Eigen::MatrixXd j(1, 2);
        j << x(1), x(0);
        return j;
      });
  CurvePoint start = Start(cross, Vec({-0.9731, 0.0}), o);
  const int towards_origin = start.tangent(0) > 0 ? 1 : -1;
  const CurveTrace trace = TraceCurve(cross, start, towards_origin, o);
  ASSERT_EQ(trace.branch_points.size(), 1u);
  const CurveBranchPoint& b = trace.branch_points.front();
  EXPECT_LE(b.x.norm(), 1e-12) << b.x.transpose();
  EXPECT_LT(trace.points[b.after].x(0), 0.0);
  EXPECT_GT(trace.points[b.after + 1].x(0), 0.0);
  for (const CurvePoint& p : trace.points) EXPECT_EQ(p.x(1), 0.0);
}

TEST(CurveContinuation, StopsOnRequestAndAtMaxPoints) {
  ContinuationOptions o = Options();
  const LambdaCurve circle = Ellipse(1.0);
  const CurvePoint start = Start(circle, Vec({1.0, 0.0}), o);
  std::atomic<bool> interrupt{true};
  StopCondition stop;
  stop.interrupt = &interrupt;
  const CurveTrace stopped = TraceCurve(circle, start, 1, o, stop);
  EXPECT_EQ(stopped.end, CurveEnd::kStopped);
  EXPECT_EQ(stopped.stopped_by, StopReason::kInterrupt);
  EXPECT_EQ(stopped.points.size(), 1u);
  int seen = 0;
  const CurveTrace called =
      TraceCurve(circle, start, 1, o, {}, [&](const CurvePoint&) { return ++seen < 5; });
  EXPECT_EQ(called.end, CurveEnd::kStopped);
  EXPECT_EQ(called.points.size(), 6u);
  o.max_points = 7;
  const CurveTrace capped = TraceCurve(circle, start, 1, o);
  EXPECT_EQ(capped.end, CurveEnd::kMaxPoints);
  EXPECT_EQ(capped.points.size(), 7u);
}

}  // namespace
}  // namespace boomerang::internal
