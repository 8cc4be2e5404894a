#include "boomerang/family/family_curve.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "boomerang/core/parallel_for.h"
#include "boomerang/model/throw_state.h"

namespace boomerang::internal {
namespace {

FamilyCurveEnd EndOf(const CurveTrace& trace, const ReturnConditions& conditions,
                     const std::vector<ThrowParameter>& traced) {
  FamilyCurveEnd end;
  switch (trace.end) {
    case CurveEnd::kMargin: {
      const ReturnConditions::Margin& m = conditions.margin(trace.margin);
      switch (m.kind) {
        case ReturnConditions::MarginKind::kLowerBound:
        case ReturnConditions::MarginKind::kUpperBound:
          end.kind = FamilyEndKind::kBound;
          end.parameter = traced[m.free_index];
          end.upper = m.kind == ReturnConditions::MarginKind::kUpperBound;
          end.description =
              fmt::format("{} reaches its {} bound in [optimize.bounds]",
                          ThrowParameterKey(end.parameter), end.upper ? "upper" : "lower");
          break;
        case ReturnConditions::MarginKind::kConstraint:
          end.kind = FamilyEndKind::kConstraint;
          end.constraint = std::string(m.constraint->key);
          end.description =
              fmt::format("the constraint optimize.{} would break beyond it", m.constraint->key);
          break;
        case ReturnConditions::MarginKind::kReturnKind:
          end.kind = FamilyEndKind::kReturnKind;
          end.description = "beyond it the flight lands (or ends) before it comes back";
          break;
      }
      break;
    }
    case CurveEnd::kStepControlFailed:
    case CurveEnd::kNoStart:
      end.kind = FamilyEndKind::kStepControl;
      end.description =
          "the step control failed: the curve ends, turns too sharply or becomes singular there";
      break;
    case CurveEnd::kClosedLoop:
      end.kind = FamilyEndKind::kClosedLoop;
      end.description = "the curve closes on itself";
      break;
    case CurveEnd::kMaxPoints:
      end.kind = FamilyEndKind::kMaxMembers;
      end.description = "max_members was reached";
      break;
    case CurveEnd::kStopped:
      end.kind = FamilyEndKind::kStopped;
      end.description = trace.stopped_by == StopReason::kInterrupt  ? "interrupted"
                        : trace.stopped_by == StopReason::kDeadline ? "the time limit passed"
                                                                    : "stopped on request";
      break;
  }
  return end;
}

ThrowParameters ThrowAt(const ReturnConditions& conditions, const Eigen::VectorXd& u) {
  const std::vector<double> free = conditions.FreeValues(u);
  ThrowParameters t = conditions.objective().problem().throw_parameters;
  SetFromThrowVector(conditions.objective().FullThrow(free.data()), &t);
  return t;
}

}  // namespace

internal::ContinuationOptions ContinuationOptionsOf(const FamilyOptions& o) {
  internal::ContinuationOptions c;
  c.initial_step = o.initial_step;
  c.min_step = o.min_step;
  c.max_step = o.max_step;
  c.max_turn = o.max_turn;
  c.tolerance = FamilyOptions::kCorrectorShareOfReturnTolerance * o.return_tolerance_m;
  return c;
}

// Both directions from the start point, merged into one curve in order: the backward trace
// reversed, then the forward one.
TracedCurve TraceBothWays(const ReturnConditions& conditions, const CurvePoint& start,
                          const std::vector<ThrowParameter>& traced, const Held& held,
                          int max_points_per_direction, const FamilyOptions& options,
                          const FamilyLimits& limits, FamilyReporter& reporter,
                          std::atomic<long>& traced_so_far, int curve_index) {
  internal::ContinuationOptions continuation = ContinuationOptionsOf(options);
  continuation.max_points = max_points_per_direction;
  std::array<CurveTrace, 2> traces;  // [0] backward, [1] forward
  const auto on_point = [&](const CurvePoint&) {
    return reporter.Report(FamilyStage::kTrace, ++traced_so_far, options.max_members, curve_index);
  };
  // Two threads at most: a refused one only makes the two directions take turns (the members'
  // loop reports refusals, CompleteMembers).
  static_cast<void>(internal::RunParallel(2, options.num_threads, [&](int k) {
    traces[k] = internal::TraceCurve(conditions, start, k == 0 ? -1 : 1, continuation, limits.trace,
                                     on_point);
  }));
  // A closed loop is the whole family: the other direction went round it the other way.
  if (traces[1].end == CurveEnd::kClosedLoop) {
    traces[0] = CurveTrace();
    traces[0].points.push_back(traces[1].points.front());
    traces[0].end = CurveEnd::kClosedLoop;
  } else if (traces[0].end == CurveEnd::kClosedLoop) {
    traces[1] = CurveTrace();
    traces[1].points.push_back(traces[0].points.front());
    traces[1].end = CurveEnd::kClosedLoop;
  }
  TracedCurve result;
  result.curve.traced = traced;
  result.curve.held = held;
  result.curve.ends[0] = EndOf(traces[0], conditions, traced);
  result.curve.ends[1] = EndOf(traces[1], conditions, traced);
  const int backward = static_cast<int>(traces[0].points.size());
  // The merged index of point k of trace d.
  const auto index = [&](int d, int k) { return d == 0 ? backward - 1 - k : backward - 1 + k; };
  const auto add = [&](const CurvePoint& p, double sign) {
    ReturnFamilyMember m;
    m.curve = curve_index;
    m.arclength = sign * p.arclength;
    m.throw_parameters = ThrowAt(conditions, p.x);
    m.smallest_singular_value = p.smallest_singular_value;
    result.members.push_back(std::move(m));
  };
  for (int k = backward - 1; k >= 1; --k) add(traces[0].points[k], -1.0);
  for (const CurvePoint& p : traces[1].points) add(p, 1.0);
  for (int d = 0; d < 2; ++d) {
    const CurveTrace& t = traces[d];
    result.flights += t.evaluations;
    result.jacobian_flights += t.jacobian_evaluations;
    result.reached_max_points = result.reached_max_points || t.end == CurveEnd::kMaxPoints;
    if (t.end == CurveEnd::kStopped && result.stopped_by == StopReason::kNone) {
      result.stopped_by = t.stopped_by;
    }
    for (const internal::CurveTurningPoint& tp : t.turning_points) {
      FamilyTurningPoint f;
      f.curve = curve_index;
      // Between points a and a + 1 of the trace: in merged order the earlier of the two.
      f.after_member = std::min(index(d, tp.after), index(d, tp.after + 1));
      f.parameter = traced[tp.coordinate];
      f.maximum = tp.maximum;
      f.throw_parameters = ThrowAt(conditions, tp.x);
      result.turning_points.push_back(f);
    }
    for (const internal::CurveBranchPoint& bp : t.branch_points) {
      FamilyBranchPoint f;
      f.curve = curve_index;
      f.after_member = std::min(index(d, bp.after), index(d, bp.after + 1));
      f.throw_parameters = ThrowAt(conditions, bp.x);
      f.smallest_singular_value = bp.smallest_singular_value;
      result.branch_points.push_back(f);
    }
  }
  const auto by_position = [](const auto& a, const auto& b) {
    return a.after_member < b.after_member;
  };
  std::stable_sort(result.turning_points.begin(), result.turning_points.end(), by_position);
  std::stable_sort(result.branch_points.begin(), result.branch_points.end(), by_position);
  result.curve.member_count = static_cast<int>(result.members.size());
  return result;
}

}  // namespace boomerang::internal
