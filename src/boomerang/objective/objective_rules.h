// Which problems the throw's objective can be built for, in the optimizer's words: the checks
// IsValidForOptimization (search/optimizer.h) and IsValidForFamily (family/return_family.h) share,
// below both, so that the family need not ask the optimizer. Internal.
#ifndef BOOMERANG_OBJECTIVE_OBJECTIVE_RULES_H_
#define BOOMERANG_OBJECTIVE_OBJECTIVE_RULES_H_

#include <string>

#include "boomerang/model/problem.h"
#include "boomerang/options/dispersion_spec.h"

namespace boomerang::internal {

// The nominal objective: IsValid(problem) (flight/simulation.h), at least one free parameter, the
// search box's rules (model/search_box_rules.h), finite constraints (every row of
// throw_constraints.h) and a finite catch_speed_weight >= 0. objective.robust and objective.prefer
// are not read.
bool IsValidNominalObjective(const Problem& problem, std::string* error);

// The robust objective's own needs (true when objective.robust is off): `dispersion` valid for
// the problem and with scatter, robust_samples within [1, kMaxRobustSamples].
bool IsValidRobustObjective(const Problem& problem, const DispersionSpec& dispersion,
                            std::string* error);

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_OBJECTIVE_RULES_H_
