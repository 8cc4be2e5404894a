#include "boomerang/core/curve_continuation.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace boomerang::internal {

std::string_view ToString(CurveEnd end) {
  switch (end) {
    case CurveEnd::kNoStart:
      return "no_start";
    case CurveEnd::kMargin:
      return "margin";
    case CurveEnd::kStepControlFailed:
      return "step_control_failed";
    case CurveEnd::kClosedLoop:
      return "closed_loop";
    case CurveEnd::kMaxPoints:
      return "max_points";
    case CurveEnd::kStopped:
      return "stopped";
  }
  return "unknown";
}

bool ContinuationOptions::IsValid(std::string* error) const {
  const auto fail = [&](std::string why) {
    if (error != nullptr) *error = std::move(why);
    return false;
  };
  if (!(min_step > 0.0) || !(min_step <= initial_step) || !(initial_step <= max_step) ||
      !std::isfinite(max_step)) {
    return fail(fmt::format(
        "the steps must satisfy 0 < min_step <= initial_step <= max_step < inf (min_step {}, "
        "initial_step {}, max_step {})",
        min_step, initial_step, max_step));
  }
  if (!(max_turn > 0.0) || !(max_turn < 1.5707963267948966)) {
    return fail("max_turn must be in (0, pi/2) rad");
  }
  if (!(growth >= 1.0) || !std::isfinite(growth)) return fail("growth must be >= 1");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return fail("tolerance must be > 0");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(contraction > 0.0) || !(contraction < 1.0)) return fail("contraction must be in (0, 1)");
  if (max_points < 1) return fail("max_points must be >= 1");
  if (!(margin_tolerance >= 0.0)) return fail("margin_tolerance must be >= 0");
  if (max_locate_iterations < 0) return fail("max_locate_iterations must be >= 0");
  if (!(turning_noise >= 0.0)) return fail("turning_noise must be >= 0");
  return true;
}

namespace {

// The unit null vector of the (n - 1) x n Jacobian, the smallest singular value, and the
// determinant of the augmented matrix with it.
struct TangentSpace {
  Eigen::VectorXd tangent;
  double smallest_singular_value = 0.0;
};

TangentSpace TangentOf(const Eigen::MatrixXd& jacobian) {
  const int n = static_cast<int>(jacobian.cols());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
  TangentSpace space;
  space.tangent = svd.matrixV().col(n - 1);
  space.smallest_singular_value = svd.singularValues()(n - 2);
  return space;
}

double AugmentedDeterminant(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& tangent) {
  const int n = static_cast<int>(jacobian.cols());
  Eigen::MatrixXd a(n, n);
  a.topRows(n - 1) = jacobian;
  a.row(n - 1) = tangent.transpose();
  return a.partialPivLu().determinant();
}

// The index of the most negative margin, or -1 when none is negative.
int MostNegative(const Eigen::VectorXd& margins) {
  int worst = -1;
  for (int j = 0; j < margins.size(); ++j) {
    if (margins(j) < 0.0 && (worst < 0 || margins(j) < margins(worst))) worst = j;
  }
  return worst;
}

// Fills the point's tangent (oriented along `along`, or with det > 0 when along is empty),
// smallest singular value and determinant from its Jacobian.
void CompleteTangent(CurvePoint* p, const Eigen::VectorXd& along) {
  const TangentSpace space = TangentOf(p->jacobian);
  p->tangent = space.tangent;
  p->smallest_singular_value = space.smallest_singular_value;
  p->determinant = AugmentedDeterminant(p->jacobian, p->tangent);
  const bool flip = along.size() > 0 ? p->tangent.dot(along) < 0.0 : p->determinant < 0.0;
  if (flip) {
    p->tangent = -p->tangent;
    p->determinant = -p->determinant;
  }
}

CurvePoint PointFrom(const Eigen::VectorXd& x, const CurveEvaluation& e) {
  CurvePoint p;
  p.x = x;
  p.f = e.f;
  p.jacobian = e.jacobian;
  p.margins = e.margins;
  return p;
}

struct Correction {
  bool converged = false;
  CurvePoint point;
  int iterations = 0;
  // The failed correction's last evaluation had a negative margin: this one (else -1).
  int negative_margin = -1;
};

class Tracer {
 public:
  Tracer(const CurveFunction& function, const ContinuationOptions& options, CurveTrace* trace)
      : f_(function), o_(options), n_(function.dimension()), trace_(trace) {}

  CurveEvaluation Evaluate(const Eigen::VectorXd& x, bool with_jacobian) {
    if (!x.allFinite()) return {};
    ++(with_jacobian ? trace_->jacobian_evaluations : trace_->evaluations);
    CurveEvaluation e = f_.Evaluate(x, with_jacobian);
    if (e.ok && (!e.f.allFinite() || (with_jacobian && !e.jacobian.allFinite()))) e.ok = false;
    return e;
  }

  // The prediction h along from.tangent, corrected on the hyperplane normal to it.
  Correction Correct(const CurvePoint& from, double h) {
    Correction c;
    const Eigen::VectorXd& t = from.tangent;
    const Eigen::VectorXd predicted = from.x + h * t;
    Eigen::MatrixXd augmented(n_, n_);
    augmented.topRows(n_ - 1) = from.jacobian;
    augmented.row(n_ - 1) = t.transpose();
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(augmented);
    Eigen::VectorXd x = predicted;
    CurveEvaluation e = Evaluate(x, false);
    double last_step = std::numeric_limits<double>::infinity();
    bool just_refreshed = false;
    const auto failed = [&]() {
      if (e.margins.size() > 0) c.negative_margin = MostNegative(e.margins);
      return c;
    };
    for (int iteration = 0;; ++iteration) {
      if (!e.ok) return failed();
      if (e.f.norm() <= o_.tolerance) {
        if (e.jacobian.size() == 0) {
          e = Evaluate(x, true);
          if (!e.ok) return failed();
        }
        if (e.f.norm() <= o_.tolerance) {
          c.point = PointFrom(x, e);
          CompleteTangent(&c.point, t);
          c.iterations = iteration;
          // The tangent may not turn by more than max_turn over one step.
          const double turn = std::acos(std::clamp(c.point.tangent.dot(t), -1.0, 1.0));
          c.converged = turn <= o_.max_turn;
          return c;
        }
      }
      if (iteration >= o_.max_iterations) return failed();
      Eigen::VectorXd residual(n_);
      residual.head(n_ - 1) = e.f;
      residual(n_ - 1) = t.dot(x - predicted);
      Eigen::VectorXd dx = -lu.solve(residual);
      if (iteration > 0 && !(dx.norm() <= o_.contraction * last_step)) {
        // The frozen matrix no longer contracts: one Newton step with a fresh Jacobian, unless
        // the last one was already fresh.
        if (just_refreshed) return failed();
        if (e.jacobian.size() == 0) {
          e = Evaluate(x, true);
          if (!e.ok) return failed();
        }
        augmented.topRows(n_ - 1) = e.jacobian;
        lu.compute(augmented);
        dx = -lu.solve(residual);
        just_refreshed = true;
      } else {
        just_refreshed = false;
      }
      last_step = dx.norm();
      x += dx;
      if (!((x - predicted).norm() <= 0.5 * h)) return failed();
      e = Evaluate(x, false);
    }
  }

  // The turning points between the last point and p, which follows it at arclength
  // p.arclength.
  void AddTurningPoints(const CurvePoint& p) {
    const CurvePoint& a = trace_->points.back();
    const double chord = p.arclength - a.arclength;
    for (int i = 0; i < n_; ++i) {
      const double t0 = a.tangent(i), t1 = p.tangent(i);
      if (!(t0 * t1 < 0.0) || std::abs(t0) + std::abs(t1) <= o_.turning_noise) continue;
      trace_->turning_points.push_back(TurningBetween(a, p, chord, i));
      trace_->turning_points.back().after = static_cast<int>(trace_->points.size()) - 1;
    }
  }

  // Appends an accepted point, with the turning and branch points between it and the last one.
  void Append(CurvePoint p) {
    const CurvePoint& a = trace_->points.back();
    p.arclength = a.arclength + (p.x - a.x).norm();
    AddTurningPoints(p);
    if (a.determinant * p.determinant < 0.0) {
      CurveBranchPoint b;
      b.after = static_cast<int>(trace_->points.size()) - 1;
      const double u = a.determinant / (a.determinant - p.determinant);
      b.x = a.x + u * (p.x - a.x);
      b.smallest_singular_value = std::min(a.smallest_singular_value, p.smallest_singular_value);
      trace_->branch_points.push_back(b);
    }
    trace_->points.push_back(std::move(p));
  }

  // The extreme of coordinate i on the cubic Hermite interpolant of a and b: its derivative, a
  // quadratic in u in [0, 1], changes sign between the ends, so bisection finds the one root.
  CurveTurningPoint TurningBetween(const CurvePoint& a, const CurvePoint& b, double chord,
                                   int i) const {
    const auto hermite = [&](double u) -> Eigen::VectorXd {
      const double u2 = u * u, u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * a.x + (u3 - 2 * u2 + u) * chord * a.tangent +
             (-2 * u3 + 3 * u2) * b.x + (u3 - u2) * chord * b.tangent;
    };
    const auto slope = [&](double u) {
      return (6 * u * u - 6 * u) * a.x(i) + (3 * u * u - 4 * u + 1) * chord * a.tangent(i) +
             (-6 * u * u + 6 * u) * b.x(i) + (3 * u * u - 2 * u) * chord * b.tangent(i);
    };
    double lo = 0.0, hi = 1.0;
    const bool rising_at_lo = slope(lo) > 0.0;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      ((slope(mid) > 0.0) == rising_at_lo ? lo : hi) = mid;
    }
    CurveTurningPoint turning;
    turning.coordinate = i;
    turning.maximum = a.tangent(i) > 0.0;
    turning.x = hermite(0.5 * (lo + hi));
    turning.arclength = a.arclength + 0.5 * (lo + hi) * chord;
    return turning;
  }

  // Whether the step from a to b came back to the start.
  bool ClosesOnStart(const CurvePoint& a, const CurvePoint& b) const {
    const CurvePoint& start = trace_->points.front();
    if (trace_->points.size() < 3 || a.tangent.dot(start.tangent) <= 0.5) return false;
    const Eigen::VectorXd d = b.x - a.x;
    const double u = (start.x - a.x).dot(d) / d.squaredNorm();
    if (!(u > 0.0)) return false;
    const Eigen::VectorXd nearest = a.x + std::min(u, 1.0) * d;
    return (start.x - nearest).norm() <= 0.5 * d.norm();
  }

  // A margin went negative at `beyond`, the correction of a step h from `from`: regula falsi
  // (Illinois) on the step for that margin's zero, keeping the last admissible point. Should
  // another margin turn out negative first at an iterate, the bracket follows that one.
  void LocateMarginCrossing(const CurvePoint& from, double h, const CurvePoint& beyond) {
    int crossed = MostNegative(beyond.margins);
    double lo = 0.0, hi = h;
    Eigen::VectorXd lo_margins = from.margins;
    double g_lo = lo_margins(crossed), g_hi = beyond.margins(crossed);
    std::optional<CurvePoint> best;
    int side = 0;  // +1: the last iterate replaced lo; -1: hi
    for (int k = 0; k < o_.max_locate_iterations; ++k) {
      const double width = hi - lo;
      double s = g_hi != g_lo ? hi - g_hi * width / (g_hi - g_lo) : 0.5 * (lo + hi);
      s = std::clamp(s, lo + 0.01 * width, hi - 0.01 * width);
      const Correction c = Correct(from, s);
      const int negative = c.converged ? MostNegative(c.point.margins) : c.negative_margin;
      if (c.converged && negative < 0) {
        lo = s;
        lo_margins = c.point.margins;
        g_lo = lo_margins(crossed);
        best = c.point;
        if (side == +1) g_hi *= 0.5;
        side = +1;
        if (g_lo <= o_.margin_tolerance) break;
        continue;
      }
      hi = s;
      if (negative >= 0 && negative != crossed) {
        crossed = negative;
        g_lo = lo_margins(crossed);
        side = 0;
      }
      if (c.converged) {
        g_hi = c.point.margins(crossed);
      }
      if (side == -1) g_lo *= 0.5;
      side = -1;
    }
    if (best) Append(*best);
    trace_->end = CurveEnd::kMargin;
    trace_->margin = crossed;
  }

  void Run(const CurvePoint& start, int direction, const StopCondition& stop,
           const CurvePointCallback& on_point) {
    CurvePoint first = start;
    first.tangent = direction * start.tangent;
    first.determinant = direction * start.determinant;
    first.arclength = 0.0;
    trace_->points.push_back(first);
    if (const int j = MostNegative(first.margins); j >= 0) {
      trace_->end = CurveEnd::kMargin;
      trace_->margin = j;
      return;
    }
    double h = o_.initial_step;
    int failure_margin = -1;
    while (true) {
      if (static_cast<int>(trace_->points.size()) >= o_.max_points) {
        trace_->end = CurveEnd::kMaxPoints;
        return;
      }
      if (const StopReason why = stop.Check(); why != StopReason::kNone) {
        trace_->end = CurveEnd::kStopped;
        trace_->stopped_by = why;
        return;
      }
      const CurvePoint from = trace_->points.back();
      const Correction c = Correct(from, h);
      if (!c.converged) {
        ++trace_->rejected_steps;
        failure_margin = c.negative_margin;
        h *= 0.5;
        if (h < o_.min_step) {
          // A flight cut by the stop condition fails like any other: say why it ended.
          if (const StopReason why = stop.Check(); why != StopReason::kNone) {
            trace_->end = CurveEnd::kStopped;
            trace_->stopped_by = why;
          } else if (failure_margin >= 0) {
            trace_->end = CurveEnd::kMargin;
            trace_->margin = failure_margin;
          } else {
            trace_->end = CurveEnd::kStepControlFailed;
          }
          return;
        }
        continue;
      }
      failure_margin = -1;
      if (MostNegative(c.point.margins) >= 0) {
        LocateMarginCrossing(from, h, c.point);
        return;
      }
      if (ClosesOnStart(from, c.point)) {
        // The last stretch, back to the start, may hold a turning point too.
        CurvePoint back_at_start = trace_->points.front();
        back_at_start.arclength = from.arclength + (back_at_start.x - from.x).norm();
        AddTurningPoints(back_at_start);
        trace_->end = CurveEnd::kClosedLoop;
        return;
      }
      Append(c.point);
      if (on_point && !on_point(trace_->points.back())) {
        trace_->end = CurveEnd::kStopped;
        return;
      }
      const double turn =
          std::acos(std::clamp(trace_->points.back().tangent.dot(from.tangent), -1.0, 1.0));
      if (c.iterations <= 3 && turn <= 0.5 * o_.max_turn) h = std::min(h * o_.growth, o_.max_step);
    }
  }

 private:
  const CurveFunction& f_;
  const ContinuationOptions& o_;
  const int n_;
  CurveTrace* trace_;
};

}  // namespace

bool CorrectOntoCurve(const CurveFunction& function, const Eigen::VectorXd& x0,
                      const ContinuationOptions& options, CurvePoint* point, long* evaluations) {
  if (function.dimension() < 2 || x0.size() != function.dimension()) {
    throw std::invalid_argument("CorrectOntoCurve: x0 must have function.dimension() >= 2 entries");
  }
  const auto evaluate = [&](const Eigen::VectorXd& x) {
    CurveEvaluation e;
    if (!x.allFinite()) return e;
    ++*evaluations;
    e = function.Evaluate(x, true);
    if (e.ok && (!e.f.allFinite() || !e.jacobian.allFinite())) e.ok = false;
    return e;
  };
  Eigen::VectorXd x = x0;
  CurveEvaluation e = evaluate(x);
  if (!e.ok) return false;
  for (int iteration = 0;; ++iteration) {
    if (e.f.norm() <= options.tolerance) {
      *point = PointFrom(x, e);
      CompleteTangent(point, Eigen::VectorXd());
      return true;
    }
    if (iteration >= 2 * options.max_iterations) return false;
    // The minimum-norm Newton step, halved (up to four times) until |F| falls.
    const Eigen::VectorXd dx = e.jacobian.completeOrthogonalDecomposition().solve(e.f);
    bool descended = false;
    for (double step = 1.0; step >= 1.0 / 16.0 && !descended; step *= 0.5) {
      const Eigen::VectorXd trial = x - step * dx;
      CurveEvaluation at_trial = evaluate(trial);
      if (at_trial.ok && at_trial.f.norm() < e.f.norm()) {
        x = trial;
        e = std::move(at_trial);
        descended = true;
      }
    }
    if (!descended) return false;
  }
}

CurveTrace TraceCurve(const CurveFunction& function, const CurvePoint& start, int direction,
                      const ContinuationOptions& options, const StopCondition& stop,
                      const CurvePointCallback& on_point) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument("TraceCurve: " + error);
  if (direction != 1 && direction != -1) {
    throw std::invalid_argument("TraceCurve: direction must be +1 or -1");
  }
  const int n = function.dimension();
  if (n < 2 || start.x.size() != n || start.tangent.size() != n || start.jacobian.rows() != n - 1 ||
      start.jacobian.cols() != n) {
    throw std::invalid_argument(
        "TraceCurve: start must be a point of the curve with its Jacobian and tangent "
        "(CorrectOntoCurve)");
  }
  CurveTrace trace;
  Tracer tracer(function, options, &trace);
  tracer.Run(start, direction, stop, on_point);
  return trace;
}

}  // namespace boomerang::internal
