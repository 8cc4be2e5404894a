// What the family reports of each member beyond its throw: its own flight, its linearised
// sensitivities and its catch probability under [dispersion]. Internal to the tracer.
#ifndef BOOMERANG_FAMILY_FAMILY_MEMBERS_H_
#define BOOMERANG_FAMILY_FAMILY_MEMBERS_H_

#include "boomerang/family/family_limits.h"
#include "boomerang/family/family_summary.h"
#include "boomerang/model/problem.h"
#include "boomerang/options/dispersion_spec.h"
#include "boomerang/options/family_options.h"

namespace boomerang::internal {

// Each member flown whole, its sensitivities, and its catch probability under [dispersion].
void CompleteMembers(const Problem& nominal, const DispersionSpec& dispersion,
                     const FamilyOptions& options, const FamilyLimits& limits,
                     FamilyReporter& reporter, ReturnFamilySummary* summary);

}  // namespace boomerang::internal

#endif  // BOOMERANG_FAMILY_FAMILY_MEMBERS_H_
