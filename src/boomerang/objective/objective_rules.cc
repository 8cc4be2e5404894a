#include "boomerang/objective/objective_rules.h"

#include <cmath>
#include <optional>

#include "boomerang/dispersion/dispersion.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/model/search_box_rules.h"
#include "boomerang/objective/throw_constraints.h"

namespace boomerang::internal {
namespace {

bool Fail(const std::string& why, std::string* error) {
  if (error != nullptr) *error = why;
  return false;
}

}  // namespace

bool IsValidNominalObjective(const Problem& problem, std::string* error) {
  if (!IsValid(problem, error)) return false;
  const OptimizationSpec& spec = problem.optimization;
  if (spec.FreeParameterCount() == 0) {
    return Fail("no throw parameter is free: give at least one range in [optimize.bounds]", error);
  }
  if (const std::optional<SearchBoxViolation> v = CheckSearchBox(problem)) {
    return Fail(v->message, error);
  }
  for (const ThrowConstraint& c : kThrowConstraints) {
    const std::optional<double> limit = c.limit(spec);
    if (limit && !std::isfinite(*limit)) return Fail("optimize constraints must be finite", error);
  }
  if (!std::isfinite(problem.objective.catch_speed_weight) ||
      problem.objective.catch_speed_weight < 0.0) {
    return Fail("objective.catch_speed_weight must be finite and >= 0", error);
  }
  return true;
}

bool IsValidRobustObjective(const Problem& problem, const DispersionSpec& dispersion,
                            std::string* error) {
  if (!problem.objective.robust) return true;
  std::string why;
  if (!IsValidForDispersion(problem, dispersion, &why)) return Fail(why, error);
  if (!dispersion.HasScatter()) {
    return Fail(
        "objective.robust needs scatter: give at least one standard deviation > 0 in "
        "[dispersion]",
        error);
  }
  if (!IsValidRobustSampleCount(problem.objective.robust_samples, &why)) return Fail(why, error);
  return true;
}

}  // namespace boomerang::internal
