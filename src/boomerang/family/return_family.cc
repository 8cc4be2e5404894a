#include "boomerang/family/return_family.h"

#include <fmt/format.h>

#include <atomic>
#include <stdexcept>
#include <utility>

#include "boomerang/core/curve_continuation.h"
#include "boomerang/dispersion/dispersion.h"
#include "boomerang/family/family_curve.h"
#include "boomerang/family/family_homotopy.h"
#include "boomerang/family/family_limits.h"
#include "boomerang/family/family_members.h"
#include "boomerang/family/family_plan.h"
#include "boomerang/family/return_conditions.h"
#include "boomerang/model/throw_parameter_units.h"
#include "boomerang/model/throw_state.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/objective_rules.h"
#include "boomerang/objective/throw_objective.h"

namespace boomerang {

bool IsValidForFamily(const Problem& problem, const DispersionSpec& dispersion,
                      std::string* error) {
  Problem nominal = problem;
  nominal.objective.robust = false;
  nominal.objective.prefer = FamilyPreference::kFirstFound;
  if (!internal::IsValidNominalObjective(nominal, error)) return false;
  return IsValidForDispersion(problem, dispersion, error);
}

namespace {

// With fewer than three free parameters the returns are isolated: the start, polished.
ReturnFamilySummary IsolatedReturn(const Problem& nominal, const DispersionSpec& dispersion,
                                   const ThrowParameters& start, const FamilyOptions& options,
                                   const internal::FamilyLimits& limits,
                                   internal::FamilyReporter& reporter) {
  ReturnFamilySummary summary;
  ThrowObjective judge(nominal, nominal.simulation);
  judge.set_stop_condition(limits.trace);
  std::vector<double> free = judge.FreeValuesInBox(ToThrowVector(start));
  // A member returns as the corrector would have it: a closest approach, within its share of the
  // tolerance.
  const auto returns = [&](const ObjectiveEvaluation& e) {
    return e.return_kind == ReturnKind::kClosestApproach &&
           ReturnsAndMeetsConstraints(
               nominal.optimization, e,
               FamilyOptions::kCorrectorShareOfReturnTolerance * options.return_tolerance_m,
               options.return_tolerance_m);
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
  internal::CompleteMembers(nominal, dispersion, options, limits, reporter, &summary);
  summary.start_member = 0;
  return summary;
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
  const internal::FamilyLimits limits(options);
  internal::FamilyReporter reporter(options, limits);
  Problem nominal = problem;
  nominal.objective.robust = false;

  // The start, clamped into the box.
  const ThrowObjective box(nominal, nominal.simulation);
  const ThrowVector<double> v =
      box.FullThrow(box.FreeValuesInBox(ToThrowVector(problem.throw_parameters)).data());
  const std::vector<ThrowParameter>& free = box.free_parameters();
  ThrowParameters start = problem.throw_parameters;
  SetFromThrowVector(v, &start);

  ReturnFamilySummary summary;
  const std::vector<ThrowParameter> traced = TracedParameters(problem);
  const bool symmetric = AzimuthIsSymmetry(problem);
  // max_members left mesh curves untraced (beside the curves it cut: their ends say so).
  bool mesh_cut_by_max_members = false;
  if (traced.size() < 3) {
    summary = IsolatedReturn(nominal, dispersion, start, options, limits, reporter);
  } else {
    const std::vector<internal::Held> plans = internal::CurvePlans(
        problem, start, traced, options.mesh_values, options.mesh_spacing, symmetric);
    std::vector<ReturnFamilyMember> members;
    std::atomic<long> traced_so_far{0};
    const internal::ContinuationOptions continuation = internal::ContinuationOptionsOf(options);
    const double slack = kConstraintSlack * options.return_tolerance_m;
    bool stopped = false;
    internal::CurvePoint start_point;
    bool have_start_point = false;
    for (size_t c = 0; c < plans.size() && !stopped; ++c) {
      const int remaining = options.max_members - static_cast<int>(members.size());
      if (remaining < 1) {
        summary.notes.push_back(
            fmt::format("{} mesh curve(s) not traced: max_members was reached", plans.size() - c));
        mesh_cut_by_max_members = true;
        break;
      }
      const Problem curve_problem = internal::CurveProblem(problem, start, traced, plans[c]);
      const internal::ReturnConditions conditions(curve_problem, slack, limits.trace);
      // A mesh curve starts from the start's point, its held values moved gradually.
      internal::CurvePoint point;
      long evaluations = 0;
      const bool on_curve =
          c == 0 ? internal::CorrectOntoCurve(
                       conditions, conditions.BoxCoordinates(conditions.objective().FreeValues(v)),
                       continuation, &point, &evaluations)
                 : have_start_point && internal::StartMeshCurve(
                                           problem, start, traced, plans[0], plans[c], start_point,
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
      internal::TracedCurve curve = internal::TraceBothWays(
          conditions, point, traced, plans[c], 1 + (remaining - 1) / 2, options, limits, reporter,
          traced_so_far, static_cast<int>(summary.curves.size()));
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
    internal::CompleteMembers(nominal, dispersion, options, limits, reporter, &summary);
  }

  summary.problem = problem;
  summary.dispersion = dispersion;
  summary.free_parameters = free;
  summary.azimuth_is_symmetry = symmetric;
  const StopReason why = limits.members.Check();
  summary.time_limit_reached = summary.time_limit_reached || why == StopReason::kDeadline;
  bool max_members = mesh_cut_by_max_members;
  for (const FamilyCurve& c : summary.curves) {
    for (const FamilyCurveEnd& end : c.ends) {
      max_members = max_members || end.kind == FamilyEndKind::kMaxMembers;
    }
  }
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
  summary.wall_time_s = limits.ElapsedSeconds();
  return summary;
}

}  // namespace boomerang
