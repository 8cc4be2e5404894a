#include "boomerang/family/family_homotopy.h"

#include <algorithm>
#include <cmath>

#include "boomerang/family/family_curve.h"
#include "boomerang/objective/local_polish.h"

namespace boomerang::internal {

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
  // The homotopy ignores the bounds and constraints: from the nearest point of the box (the polish
  // clamps its start into it), the local stage (bounds as bounds, constraints as hinges) finds an
  // admissible return nearby.
  const internal::LocalPolishResult polish =
      internal::RunLocalPolish(target.objective(), target.FreeValues(current.x), 50, limits.trace,
                               [](double) { return true; });
  *evaluations += polish.evaluations;
  return internal::CorrectOntoCurve(target, target.BoxCoordinates(polish.best), continuation, point,
                                    evaluations);
}

}  // namespace boomerang::internal
