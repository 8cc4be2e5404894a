#include "boomerang/family/return_family.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "boomerang/core/curve_continuation.h"
#include "boomerang/core/parallel_for.h"
#include "boomerang/dispersion/dispersion.h"
#include "boomerang/family/miss_sensitivities.h"
#include "boomerang/family/return_conditions.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/model/throw_parameter_units.h"
#include "boomerang/model/throw_state.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/objective_rules.h"
#include "boomerang/objective/throw_objective.h"

namespace boomerang {

std::string_view ToString(FamilyTermination type) {
  switch (type) {
    case FamilyTermination::kTraced:
      return "traced";
    case FamilyTermination::kMaxMembers:
      return "max_members";
    case FamilyTermination::kNoStart:
      return "no_start";
    case FamilyTermination::kTimeLimit:
      return "time_limit";
    case FamilyTermination::kInterrupted:
      return "interrupted";
    case FamilyTermination::kForcedStop:
      return "forced_stop";
  }
  return "unknown";
}

std::string_view ToString(FamilyEndKind kind) {
  switch (kind) {
    case FamilyEndKind::kBound:
      return "bound";
    case FamilyEndKind::kConstraint:
      return "constraint";
    case FamilyEndKind::kReturnKind:
      return "return_kind";
    case FamilyEndKind::kStepControl:
      return "step_control";
    case FamilyEndKind::kClosedLoop:
      return "closed_loop";
    case FamilyEndKind::kMaxMembers:
      return "max_members";
    case FamilyEndKind::kStopped:
      return "stopped";
  }
  return "unknown";
}

bool IsValidForFamily(const Problem& problem, const DispersionSpec& dispersion,
                      std::string* error) {
  Problem nominal = problem;
  nominal.objective.robust = false;
  nominal.objective.prefer = FamilyPreference::kFirstFound;
  if (!internal::IsValidNominalObjective(nominal, error)) return false;
  return IsValidForDispersion(problem, dispersion, error);
}

bool AzimuthIsSymmetry(const Problem& problem) {
  const Eigen::Vector3d c = problem.CatchPoint();
  return problem.environment.wind_speed == 0.0 &&
         problem.environment.gust_inertial.head<2>().isZero() && c(0) == 0.0 && c(1) == 0.0;
}

std::vector<ThrowParameter> TracedParameters(const Problem& problem) {
  std::vector<ThrowParameter> order = {ThrowParameter::kAzimuth,   ThrowParameter::kLayover,
                                       ThrowParameter::kElevation, ThrowParameter::kSpeed,
                                       ThrowParameter::kSpinRate,  ThrowParameter::kReleaseHeight,
                                       ThrowParameter::kPitch,     ThrowParameter::kSpinPhase};
  if (AzimuthIsSymmetry(problem)) std::rotate(order.begin(), order.begin() + 1, order.end());
  std::vector<ThrowParameter> traced;
  for (ThrowParameter p : order) {
    if (problem.optimization.bounds[static_cast<int>(p)] && traced.size() < 3) traced.push_back(p);
  }
  // In ThrowParameter order, as the objective lists its free parameters.
  std::sort(traced.begin(), traced.end());
  return traced;
}

namespace {

using internal::CurveEnd;
using internal::CurvePoint;
using internal::CurveTrace;
using internal::ReturnConditions;

// The time limit and the interrupt, on the options' clock: tracing stops at
// kTraceShareOfTimeLimit of the limit or at an interrupt; the members' dispersions at the limit
// or at an interrupt; their own flights (the figures reported) only at the limit, so that an
// interrupted family still reports its members.
struct FamilyLimits {
  const Clock* clock = nullptr;
  double start_s = 0.0;
  StopCondition trace;
  StopCondition members;
  StopCondition answer;

  explicit FamilyLimits(const FamilyOptions& o)
      : clock(o.clock != nullptr ? o.clock : &SteadyClock()), start_s(clock->Seconds()) {
    const double limit = std::min(o.max_time_s, 1e9);
    trace.clock = members.clock = answer.clock = clock;
    trace.deadline_s = start_s + FamilyOptions::kTraceShareOfTimeLimit * limit;
    members.deadline_s = answer.deadline_s = start_s + limit;
    trace.interrupt = members.interrupt = o.interrupt;
  }
  double Elapsed() const { return clock->Seconds() - start_s; }
};

// Serialises the progress callback from the threads and remembers a stop request.
class FamilyReporter {
 public:
  FamilyReporter(const FamilyOptions& o, const FamilyLimits& limits)
      : callback_(o.progress), limits_(limits) {}
  bool Report(FamilyStage stage, long members, long total, int curve) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return false;
    if (callback_ && !callback_(FamilyProgress{stage, members, total, curve, limits_.Elapsed()})) {
      stopped_ = true;
    }
    return !stopped_;
  }
  bool stopped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopped_;
  }

 private:
  std::function<bool(const FamilyProgress&)> callback_;
  const FamilyLimits& limits_;
  std::mutex mutex_;
  bool stopped_ = false;
};

using Held = std::vector<std::pair<ThrowParameter, double>>;

// The problem of one curve: the traced parameters free, the held ones at their values in its
// [throw], exact throws only.
Problem CurveProblem(const Problem& base, const ThrowParameters& start,
                     const std::vector<ThrowParameter>& traced, const Held& held) {
  Problem p = base;
  p.objective.robust = false;
  ThrowVector<double> v = ToThrowVector(start);
  for (const auto& [parameter, value] : held) v[static_cast<int>(parameter)] = value;
  SetFromThrowVector(v, &p.throw_parameters);
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto parameter = static_cast<ThrowParameter>(i);
    if (std::find(traced.begin(), traced.end(), parameter) == traced.end()) {
      p.optimization.bounds[i].reset();
    }
  }
  return p;
}

// The held values of every curve: the start's first, then the mesh around them, mesh_spacing of
// each meshed parameter's bounds apart (the symmetric azimuth stays at the start's); values
// outside the bounds are left out.
std::vector<Held> CurvePlans(const Problem& problem, const ThrowParameters& start,
                             const std::vector<ThrowParameter>& traced, int mesh_values,
                             double mesh_spacing, bool symmetric) {
  const ThrowVector<double> v = ToThrowVector(start);
  Held at_start;
  std::vector<int> meshed;  // indices into at_start
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto p = static_cast<ThrowParameter>(i);
    if (!problem.optimization.bounds[i] ||
        std::find(traced.begin(), traced.end(), p) != traced.end()) {
      continue;
    }
    if (!(symmetric && p == ThrowParameter::kAzimuth)) {
      meshed.push_back(static_cast<int>(at_start.size()));
    }
    at_start.push_back({p, v[i]});
  }
  std::vector<Held> plans = {at_start};
  long combinations = 1;
  for (size_t k = 0; k < meshed.size(); ++k) combinations *= mesh_values;
  for (long c = 0; c < combinations; ++c) {
    Held held = at_start;
    long rest = c;
    bool inside = true, moved = false;
    for (const int k : meshed) {
      const ParameterBounds& b = *problem.optimization.bounds[static_cast<int>(held[k].first)];
      const long j = rest % mesh_values - (mesh_values - 1) / 2;
      rest /= mesh_values;
      held[k].second += static_cast<double>(j) * mesh_spacing * (b.upper - b.lower);
      inside = inside && held[k].second >= b.lower && held[k].second <= b.upper;
      moved = moved || j != 0;
    }
    if (inside && moved) plans.push_back(std::move(held));
  }
  return plans;
}

internal::ContinuationOptions ContinuationOptionsOf(const FamilyOptions& o) {
  internal::ContinuationOptions c;
  c.initial_step = o.initial_step;
  c.min_step = o.min_step;
  c.max_step = o.max_step;
  c.max_turn = o.max_turn;
  c.tolerance = FamilyOptions::kCorrectorShareOfReturnTolerance * o.return_tolerance_m;
  return c;
}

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

// How one traced curve ended and what it holds.
struct TracedCurve {
  FamilyCurve curve;
  std::vector<ReturnFamilyMember> members;         // their flights and forgiveness come later
  std::vector<FamilyTurningPoint> turning_points;  // after_member counted within the curve
  std::vector<FamilyBranchPoint> branch_points;
  long flights = 0, jacobian_flights = 0;
  bool reached_max_points = false;
  StopReason stopped_by = StopReason::kNone;
};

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

// Each member flown whole, its sensitivities, and its catch probability under [dispersion].
void CompleteMembers(const Problem& nominal, const DispersionSpec& dispersion,
                     const FamilyOptions& options, const FamilyLimits& limits,
                     FamilyReporter& reporter, ReturnFamilySummary* summary) {
  std::vector<ReturnFamilyMember>& members = summary->members;
  const int count = static_cast<int>(members.size());
  const bool scatter = dispersion.HasScatter() && options.dispersion_samples > 0;
  DispersionSpec spec = dispersion;
  spec.samples = std::min(spec.samples, options.dispersion_samples);
  // The members run in parallel; a family of fewer members than threads gives each member's
  // sensitivity flights the rest.
  const int threads_per_member = std::max(1, options.num_threads / std::max(count, 1));
  std::atomic<long> done{0}, member_flights{0}, sensitivity_flights{0}, jacobian_flights{0};
  summary->threads_refused = internal::RunParallel(count, options.num_threads, [&](int k) {
    ReturnFamilyMember& m = members[k];
    Problem p = nominal;
    p.throw_parameters = m.throw_parameters;
    FlightRunOptions run;
    run.record_samples = false;
    run.stop = limits.answer;
    m.flight = Simulate(p, run);
    // The member's own flight runs on after a Ctrl-C (its figures are the answer), its
    // sensitivity flights and dispersion stop with it: ten flights or more a member that the
    // user asked not to wait for. Its forgiveness is then unknown (docs/family.md).
    const internal::MissSensitivities sensitivities = internal::ComputeMissSensitivities(
        p, m.flight.return_point.velocity, limits.members, threads_per_member);
    m.forgiveness.sensitivities = sensitivities.sensitivities;
    m.forgiveness.linearized_miss = sensitivities.linearized_miss;
    long flown = 1;
    if (scatter) {
      DispersionOptions d;
      d.num_threads = 1;  // the members run in parallel instead
      d.compute_sensitivity = false;
      d.stop = limits.members;
      d.clock = limits.clock;
      const DispersionResult r = RunDispersion(p, spec, d);
      if (r.HasCatchStatistics()) m.forgiveness.catch_probability = r.catch_probability;
      if (r.HasReturnStatistics()) m.forgiveness.rms_miss = r.rms_miss;
      flown += r.flown_samples;
    }
    member_flights += flown;
    sensitivity_flights += sensitivities.flights;
    jacobian_flights += sensitivities.jacobian_flights;
    reporter.Report(FamilyStage::kMembers, ++done, count, m.curve);
  });
  summary->member_flights += member_flights;
  summary->sensitivity_flights += sensitivity_flights;
  summary->jacobian_flights += jacobian_flights;
}

// With fewer than three free parameters the returns are isolated: the start, polished.
ReturnFamilySummary IsolatedReturn(const Problem& nominal, const DispersionSpec& dispersion,
                                   const ThrowParameters& start, const FamilyOptions& options,
                                   const FamilyLimits& limits, FamilyReporter& reporter) {
  ReturnFamilySummary summary;
  ThrowObjective judge(nominal, nominal.simulation);
  judge.set_stop_condition(limits.trace);
  std::vector<double> free = judge.FreeValues(ToThrowVector(start));
  for (size_t i = 0; i < free.size(); ++i) {
    free[i] = std::clamp(free[i], judge.lower_bounds()[i], judge.upper_bounds()[i]);
  }
  const auto returns = [&](const ObjectiveEvaluation& e) {
    return !e.failed && e.return_kind == ReturnKind::kClosestApproach &&
           e.miss_distance <=
               FamilyOptions::kCorrectorShareOfReturnTolerance * options.return_tolerance_m &&
           DescribeConstraintViolations(nominal.optimization, e,
                                        kConstraintSlack * options.return_tolerance_m)
               .empty();
  };
  ObjectiveEvaluation e = judge.Evaluate(free.data());
  ++summary.flights;
  if (!returns(e)) {
    const internal::LocalPolishResult polish =
        internal::RunLocalPolish(judge, free, 50, limits.trace, [](double) { return true; });
    summary.jacobian_flights += polish.evaluations;
    free = polish.best;
    e = judge.Evaluate(free.data());
    ++summary.flights;
  }
  if (!returns(e)) return summary;
  ReturnFamilyMember member;
  SetFromThrowVector(judge.FullThrow(free.data()), &member.throw_parameters);
  FamilyCurve curve;
  for (ThrowParameter p : judge.free_parameters()) curve.traced.push_back(p);
  curve.member_count = 1;
  for (FamilyCurveEnd& end : curve.ends) {
    end.kind = FamilyEndKind::kStepControl;
    end.description = "with fewer than three free parameters the returns are isolated points";
  }
  summary.curves.push_back(curve);
  summary.members.push_back(member);
  CompleteMembers(nominal, dispersion, options, limits, reporter, &summary);
  summary.start_member = 0;
  return summary;
}

// A mesh curve's start, by homotopy from the start point (on the curve of the start's held
// values): the held values move towards the plan's in steps of at most max_step of their bounds,
// and after each step the point is corrected onto the new curve by minimum-norm Newton; a step
// that fails is halved, down to min_step. Local polishing from the start with the held values
// moved at once fails for moves of a third of the bounds (it lands where the gradient vanishes
// far from any return). The homotopy's end may lie outside the box or break a constraint: the
// local stage then polishes it from the nearest point of the box.
bool StartMeshCurve(const Problem& problem, const ThrowParameters& start,
                    const std::vector<ThrowParameter>& traced, const Held& from_held,
                    const Held& to_held, const CurvePoint& from_point,
                    const ReturnConditions& target, const FamilyOptions& options,
                    const FamilyLimits& limits, CurvePoint* point, long* evaluations) {
  double distance = 0.0;  // in box units of the held parameters
  for (size_t k = 0; k < to_held.size(); ++k) {
    const ParameterBounds& b = *problem.optimization.bounds[static_cast<int>(to_held[k].first)];
    distance =
        std::max(distance, std::abs(to_held[k].second - from_held[k].second) / (b.upper - b.lower));
  }
  const internal::ContinuationOptions continuation = ContinuationOptionsOf(options);
  const double slack = kConstraintSlack * options.return_tolerance_m;
  CurvePoint current = from_point;
  double done = 0.0;
  double step = std::min(1.0, options.max_step / std::max(distance, 1e-300));
  while (done < 1.0) {
    if (limits.trace.ShouldStop()) return false;
    const double next = std::min(1.0, done + step);
    Held held = from_held;
    for (size_t k = 0; k < held.size(); ++k) {
      held[k].second = from_held[k].second + next * (to_held[k].second - from_held[k].second);
    }
    const ReturnConditions conditions(CurveProblem(problem, start, traced, held), slack,
                                      limits.trace);
    CurvePoint corrected;
    if (internal::CorrectOntoCurve(conditions, current.x, continuation, &corrected, evaluations)) {
      current = corrected;
      done = next;
      step = std::min(1.5 * step, options.max_step / std::max(distance, 1e-300));
    } else {
      step *= 0.5;
      if (step * distance < options.min_step) return false;
    }
  }
  if (current.margins.minCoeff() >= 0.0) {
    *point = current;
    return true;
  }
  // The homotopy ignores the bounds and constraints: from the nearest point of the box, the local
  // stage (bounds as bounds, constraints as hinges) finds an admissible return nearby.
  std::vector<double> free = target.FreeValues(current.x);
  for (size_t i = 0; i < free.size(); ++i) {
    free[i] = std::clamp(free[i], target.objective().lower_bounds()[i],
                         target.objective().upper_bounds()[i]);
  }
  const internal::LocalPolishResult polish = internal::RunLocalPolish(
      target.objective(), free, 50, limits.trace, [](double) { return true; });
  *evaluations += polish.evaluations;
  return internal::CorrectOntoCurve(target, target.BoxCoordinates(polish.best), continuation, point,
                                    evaluations);
}

std::string DescribeEnds(const FamilyCurve& c) {
  if (c.ends[0].kind == FamilyEndKind::kClosedLoop) return "the curve closes on itself";
  return fmt::format("one end: {}; the other: {}", c.ends[0].description, c.ends[1].description);
}

}  // namespace

ReturnFamilySummary TraceReturnFamily(const Problem& problem, const FamilyOptions& options,
                                      const DispersionSpec& dispersion) {
  std::string error;
  if (!IsValidForFamily(problem, dispersion, &error)) {
    throw std::invalid_argument("TraceReturnFamily: " + error);
  }
  if (!options.IsValid(&error)) throw std::invalid_argument("TraceReturnFamily: " + error);
  const FamilyLimits limits(options);
  FamilyReporter reporter(options, limits);
  Problem nominal = problem;
  nominal.objective.robust = false;

  // The start, clamped into the box.
  ThrowVector<double> v = ToThrowVector(problem.throw_parameters);
  std::vector<ThrowParameter> free;
  for (int i = 0; i < kThrowParameterCount; ++i) {
    if (const auto& b = problem.optimization.bounds[i]) {
      v[i] = std::clamp(v[i], b->lower, b->upper);
      free.push_back(static_cast<ThrowParameter>(i));
    }
  }
  ThrowParameters start = problem.throw_parameters;
  SetFromThrowVector(v, &start);

  ReturnFamilySummary summary;
  const std::vector<ThrowParameter> traced = TracedParameters(problem);
  const bool symmetric = AzimuthIsSymmetry(problem);
  if (traced.size() < 3) {
    summary = IsolatedReturn(nominal, dispersion, start, options, limits, reporter);
  } else {
    const std::vector<Held> plans =
        CurvePlans(problem, start, traced, options.mesh_values, options.mesh_spacing, symmetric);
    std::vector<ReturnFamilyMember> members;
    std::atomic<long> traced_so_far{0};
    const internal::ContinuationOptions continuation = ContinuationOptionsOf(options);
    const double slack = kConstraintSlack * options.return_tolerance_m;
    bool stopped = false;
    CurvePoint start_point;
    bool have_start_point = false;
    for (size_t c = 0; c < plans.size() && !stopped; ++c) {
      const int remaining = options.max_members - static_cast<int>(members.size());
      if (remaining < 1) {
        summary.notes.push_back(
            fmt::format("{} mesh curve(s) not traced: max_members was reached", plans.size() - c));
        break;
      }
      const Problem curve_problem = CurveProblem(problem, start, traced, plans[c]);
      const ReturnConditions conditions(curve_problem, slack, limits.trace);
      // A mesh curve starts from the start's point, its held values moved gradually.
      CurvePoint point;
      long evaluations = 0;
      const bool on_curve =
          c == 0 ? internal::CorrectOntoCurve(
                       conditions, conditions.BoxCoordinates(conditions.objective().FreeValues(v)),
                       continuation, &point, &evaluations)
                 : have_start_point &&
                       StartMeshCurve(problem, start, traced, plans[0], plans[c], start_point,
                                      conditions, options, limits, &point, &evaluations);
      summary.jacobian_flights += evaluations;
      if (c == 0 && on_curve) {
        start_point = point;
        have_start_point = true;
      }
      if (!on_curve || point.margins.minCoeff() < 0.0) {
        if (c == 0) break;
        std::string where;
        for (const auto& [parameter, value] : plans[c]) {
          where +=
              fmt::format("{}{} = {:.4g}", where.empty() ? "" : ", ", ThrowParameterKey(parameter),
                          value / FileUnitOf(parameter).si_per_unit);
        }
        summary.notes.push_back(
            fmt::format("no returning throw that meets the constraints was found at {}", where));
        stopped = limits.trace.ShouldStop() || reporter.stopped();
        continue;
      }
      if (c == 0) summary.start_member = 0;  // set below to its merged index
      TracedCurve curve =
          TraceBothWays(conditions, point, traced, plans[c], 1 + (remaining - 1) / 2, options,
                        limits, reporter, traced_so_far, static_cast<int>(summary.curves.size()));
      if (c == 0) {
        for (int k = 0; k < curve.curve.member_count; ++k) {
          if (curve.members[k].arclength == 0.0) summary.start_member = k;
        }
      }
      const int first = static_cast<int>(members.size());
      curve.curve.first_member = first;
      for (FamilyTurningPoint& t : curve.turning_points) t.after_member += first;
      for (FamilyBranchPoint& b : curve.branch_points) b.after_member += first;
      summary.curves.push_back(curve.curve);
      summary.turning_points.insert(summary.turning_points.end(), curve.turning_points.begin(),
                                    curve.turning_points.end());
      summary.branch_points.insert(summary.branch_points.end(), curve.branch_points.begin(),
                                   curve.branch_points.end());
      for (ReturnFamilyMember& m : curve.members) members.push_back(std::move(m));
      summary.flights += curve.flights;
      summary.jacobian_flights += curve.jacobian_flights;
      summary.time_limit_reached =
          summary.time_limit_reached || curve.stopped_by == StopReason::kDeadline;
      stopped = curve.stopped_by != StopReason::kNone || reporter.stopped();
    }
    // A flight the deadline cut fails like any other; past the deadline, what ended the tracing
    // may have been the limit.
    summary.time_limit_reached =
        summary.time_limit_reached || limits.trace.Check() == StopReason::kDeadline;
    summary.members = std::move(members);
    CompleteMembers(nominal, dispersion, options, limits, reporter, &summary);
  }

  summary.problem = problem;
  summary.dispersion = dispersion;
  summary.free_parameters = free;
  summary.azimuth_is_symmetry = symmetric;
  const StopReason why = limits.members.Check();
  summary.time_limit_reached = summary.time_limit_reached || why == StopReason::kDeadline;
  bool max_members = false;
  for (const FamilyCurve& c : summary.curves) {
    for (const FamilyCurveEnd& end : c.ends) {
      max_members = max_members || end.kind == FamilyEndKind::kMaxMembers;
    }
  }
  max_members = max_members || (!summary.notes.empty() &&
                                summary.notes.back().find("max_members") != std::string::npos);
  const long n = static_cast<long>(summary.members.size());
  const std::string found =
      fmt::format("{} returning throw{} on {} curve{}", n, n == 1 ? "" : "s", summary.curves.size(),
                  summary.curves.size() == 1 ? "" : "s");
  if (why == StopReason::kInterrupt) {
    summary.termination_type = FamilyTermination::kInterrupted;
    summary.message = "interrupted; " + found + " so far";
  } else if (reporter.stopped()) {
    summary.termination_type = FamilyTermination::kForcedStop;
    summary.message = "stopped on request; " + found + " so far";
  } else if (summary.time_limit_reached) {
    summary.termination_type = FamilyTermination::kTimeLimit;
    summary.message =
        fmt::format("the time limit of {:.3g} s passed; {} so far", options.max_time_s, found);
  } else if (summary.members.empty()) {
    summary.termination_type = FamilyTermination::kNoStart;
    summary.message =
        "the start does not return within the tolerance and could not be corrected onto the "
        "family (optimize first)";
  } else if (max_members) {
    summary.termination_type = FamilyTermination::kMaxMembers;
    summary.message = fmt::format("max_members ({}) reached: {}", options.max_members, found);
  } else {
    summary.termination_type = FamilyTermination::kTraced;
    summary.message = "traced " + found + "; " + DescribeEnds(summary.curves.front());
  }
  summary.wall_time_s = limits.Elapsed();
  return summary;
}

}  // namespace boomerang
