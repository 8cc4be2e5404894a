// Pseudo-arclength continuation of the solution curve of F(x) = 0, F: R^n -> R^(n-1): the set of
// exact returns of a throw with three free parameters is such a curve (family/return_family.h),
// and so is a circle in the plane. Generic over F, so that its step control and stopping rules are
// tested on curves whose answers are known (tests/curve_continuation_test.cc) before it runs on
// flights; a kernel that knows nothing of boomerangs, hence in core/. Internal (its user is the
// family tracer).
//
// From a point x_k on the curve with unit tangent t_k (the null vector of F'(x_k)), a step of
// length h is predicted along the tangent, x_p = x_k + h t_k, and corrected by Newton's method on
// the n equations F(x) = 0, t_k . (x - x_p) = 0: the hyperplane through x_p normal to the tangent
// cuts the curve at one point even where the curve turns back in every coordinate (a fold in a
// parameter is no obstacle, as it is to continuation in a parameter). The corrector freezes the
// augmented matrix [F'(x_k); t_k^T] (the chord method: one Jacobian per accepted point, the
// iterates cost a value of F each) and takes a fresh Jacobian only when the iteration stops
// contracting; the accepted point's Jacobian gives its tangent.
//
// Step control: a correction fails when F cannot be evaluated, when the iteration does not
// contract to |F| <= tolerance within max_iterations, when it moves farther than half a step
// from the prediction, or when the tangent turns by more than max_turn: the step is halved and
// retried; after easy steps it grows by `growth` up to max_step. The trace ends
// - at a margin: every evaluation carries margins that are >= 0 where a point is admissible
//   (bounds, constraints, the kind of return); where one becomes negative the crossing is located
//   by regula falsi (Illinois) on the step length, and the last admissible point is kept;
// - when the step would have to shrink below min_step (an end of the curve's domain, a cusp, a
//   singular point the corrector cannot pass): kStepControlFailed, or kMargin when the failed
//   corrections ended at points with a negative margin;
// - when the curve closes on its start (kClosedLoop), after max_points, or when stopped.
// Turning points (a coordinate's extreme along the curve: the tangent's component changes sign)
// and branch points (the sign of det [F'; t^T] changes: F' lost rank between two points, where
// another branch of solutions crosses) are reported, not stops.
#ifndef BOOMERANG_CORE_CURVE_CONTINUATION_H_
#define BOOMERANG_CORE_CURVE_CONTINUATION_H_

#include <Eigen/Core>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/core/stop_condition.h"

namespace boomerang::internal {

// F at one point.
struct CurveEvaluation {
  bool ok = false;           // false: F cannot be evaluated here (outside its domain)
  Eigen::VectorXd f;         // n - 1 values
  Eigen::MatrixXd jacobian;  // (n - 1) x n, when asked for (empty otherwise)
  // >= 0 where the point is admissible; num_margins() of them.
  Eigen::VectorXd margins;
};

class CurveFunction {
 public:
  virtual ~CurveFunction() = default;
  virtual int dimension() const = 0;  // n >= 2
  virtual int num_margins() const { return 0; }
  // F at x, with its Jacobian when with_jacobian. Deterministic: the same x gives the same
  // values, with or without the Jacobian.
  virtual CurveEvaluation Evaluate(const Eigen::VectorXd& x, bool with_jacobian) const = 0;
};

struct ContinuationOptions {
  double initial_step = 0.02;  // h, in the units of x
  double min_step = 1e-4;
  double max_step = 0.05;
  // The largest angle between the tangents of successive points [rad]: bounds how far the
  // curve can stray from the chord between them (about h max_turn / 8) and keeps the corrector
  // from jumping to a nearby branch.
  double max_turn = 0.25;
  double growth = 1.5;       // the step's growth after an easy step
  double tolerance = 1e-10;  // |F| at which a point counts as on the curve
  int max_iterations = 8;    // corrector iterations per step
  // The corrector's |dx| must shrink by at least this factor per iteration.
  double contraction = 0.5;
  int max_points = 200;  // per trace, the start included
  // A located margin crossing is kept once the margin is within [0, margin_tolerance], or after
  // max_locate_iterations corrections (a margin that jumps, such as the kind of a return, is
  // then bracketed to about 2^-max_locate_iterations of a step).
  double margin_tolerance = 1e-6;
  int max_locate_iterations = 12;
  // A tangent component smaller than this at both points is taken as zero: a coordinate that
  // does not change along the curve has no turning points.
  double turning_noise = 1e-6;

  bool IsValid(std::string* error) const;
};

struct CurvePoint {
  Eigen::VectorXd x;
  Eigen::VectorXd f;
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd margins;
  Eigen::VectorXd tangent;               // unit, oriented along the trace
  double arclength = 0.0;                // the sum of the chords from the start
  double smallest_singular_value = 0.0;  // of F'(x): 0 where F' loses rank
  double determinant = 0.0;              // det [F'(x); tangent^T]: changes sign where F' loses rank
};

enum class CurveEnd {
  kNoStart,            // the start could not be corrected onto the curve
  kMargin,             // a margin became negative (CurveTrace::margin says which)
  kStepControlFailed,  // the step would have to shrink below min_step
  kClosedLoop,         // the curve came back to its start
  kMaxPoints,
  kStopped,  // the stop condition or the callback
};
std::string_view ToString(CurveEnd end);

// A coordinate's extreme along the curve, between points `after` and `after + 1`, from the
// cubic Hermite interpolant of the two points and their tangents.
struct CurveTurningPoint {
  int after = 0;
  int coordinate = 0;
  bool maximum = false;  // the coordinate grows before it and falls after it
  Eigen::VectorXd x;     // the interpolated point
  double arclength = 0.0;
};

// det [F'; t^T] changed sign between points `after` and `after + 1`: F' lost rank in between.
struct CurveBranchPoint {
  int after = 0;
  Eigen::VectorXd x;                     // where the determinant's linear interpolant vanishes
  double smallest_singular_value = 0.0;  // the smaller of the two points'
};

struct CurveTrace {
  std::vector<CurvePoint> points;  // points[0] is the start
  CurveEnd end = CurveEnd::kNoStart;
  int margin = -1;                            // kMargin: which margin
  StopReason stopped_by = StopReason::kNone;  // kStopped by the stop condition: why
  std::vector<CurveTurningPoint> turning_points;
  std::vector<CurveBranchPoint> branch_points;
  long evaluations = 0;           // of F alone
  long jacobian_evaluations = 0;  // of F and F'
  long rejected_steps = 0;
};

// Newton's minimum-norm correction of x0 onto the curve (x <- x - F'^+ F, the nearest point to
// first order, halving a step that does not reduce |F|), with the tangent oriented so that
// det [F'; t^T] > 0. False when it does not reach |F| <= tolerance in 2 max_iterations
// iterations or F cannot be evaluated; *evaluations counts every evaluation (each with F').
bool CorrectOntoCurve(const CurveFunction& function, const Eigen::VectorXd& x0,
                      const ContinuationOptions& options, CurvePoint* point, long* evaluations);

// Called after every accepted point; returns false to stop (CurveEnd::kStopped).
using CurvePointCallback = std::function<bool(const CurvePoint&)>;

// Traces from `start` (a point on the curve, as CorrectOntoCurve gives) in the direction
// `direction` (+1: along start.tangent, -1: against it) until one of the ends above. The
// tangents of the returned points are oriented along the trace. Precondition:
// options.IsValid(), direction = +-1 and start.x of function.dimension(); throws
// std::invalid_argument otherwise. `stop` is checked before every correction.
CurveTrace TraceCurve(const CurveFunction& function, const CurvePoint& start, int direction,
                      const ContinuationOptions& options, const StopCondition& stop = {},
                      const CurvePointCallback& on_point = {});

}  // namespace boomerang::internal

#endif  // BOOMERANG_CORE_CURVE_CONTINUATION_H_
