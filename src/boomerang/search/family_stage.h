// The optimizer's family stage (objective.prefer other than first_found, docs/optimizer.md): the
// family of exact returns through the nominal answer, traced with the FamilyOptions handed to
// Optimize in the time left to the searches, and the answer replaced by the member the
// preference picks.
// Internal to the optimizer.
#ifndef BOOMERANG_SEARCH_FAMILY_STAGE_H_
#define BOOMERANG_SEARCH_FAMILY_STAGE_H_

#include "boomerang/model/problem.h"
#include "boomerang/objective/optimization_limits.h"
#include "boomerang/objective/progress_reporter.h"
#include "boomerang/options/dispersion_spec.h"
#include "boomerang/options/family_options.h"
#include "boomerang/options/optimizer_options.h"
#include "boomerang/search/optimization_summary.h"

namespace boomerang::internal {

// `summary` is the finished nominal summary of `problem`; nothing happens unless it converged
// and problem.objective.prefer asks for a choice. `family` gives the tracing settings (the rest
// are the optimizer's), `dispersion` the scatter most_forgiving judges by (preconditions:
// IsValidForOptimization(problem, dispersion, family)). Sets summary->family, and replaces its
// best_throw, problem's [throw], flight, miss_distance and constraint_violations with the chosen
// member's when that is another throw.
void RunFamilyStage(const Problem& problem, const OptimizerOptions& options,
                    const DispersionSpec& dispersion, const FamilyOptions& family,
                    const OptimizationLimits& limits, ProgressReporter& reporter,
                    OptimizationSummary* summary);

}  // namespace boomerang::internal

#endif  // BOOMERANG_SEARCH_FAMILY_STAGE_H_
