// The launch-condition optimizer: how to throw a given boomerang in given air so that it comes
// back to the catch point. A global NLopt search over the free throw parameters finds the basin,
// Ceres polishes each candidate as a least-squares problem on the miss vector with exact
// Jacobians, and the best is flown again with the problem's own integrator settings.
#ifndef BOOMERANG_SEARCH_OPTIMIZER_H_
#define BOOMERANG_SEARCH_OPTIMIZER_H_

#include "boomerang/model/problem.h"
#include "boomerang/options/dispersion_spec.h"
#include "boomerang/options/family_options.h"
#include "boomerang/options/optimizer_options.h"
#include "boomerang/search/optimization_summary.h"

namespace boomerang {

// Why a problem cannot be optimized with these settings: IsValid(problem) fails, no parameter is
// free, bounds are not finite or not lower < upper, a free parameter has no effect (layover, spin
// phase or pitch with attitude_zxz), or a constraint is not finite; with objective.robust,
// IsValidForDispersion(problem, dispersion) fails, dispersion has no scatter or robust_samples
// is outside [1, kMaxRobustSamples]; with objective.prefer other than first_found,
// family.IsValid() or IsValidForDispersion(problem, dispersion) fails. A nominal problem
// (neither robust nor prefer) reads neither setting: pass default ones. A [throw] value outside
// its bounds is not an error: the search starts from the nearest point of the box.
bool IsValidForOptimization(const Problem& problem, const DispersionSpec& dispersion,
                            const FamilyOptions& family, std::string* error);

// The throw that brings the boomerang back to problem's catch point. Beside the options of the
// search, it takes what two objectives need: `dispersion`, the scatter objective.robust
// optimises over and judges by (and objective.prefer = most_forgiving judges the family's
// members by), and `family`, how the family stage traces the family of returns
// (objective.prefer other than first_found; its return_tolerance_m, num_threads, clock, interrupt
// and progress are replaced by the optimizer's own, and its max_time_s is cut to what is left of
// the searches' share of options.max_time_s). Neither is read for a nominal problem.
// Preconditions: IsValidForOptimization(problem, dispersion, family), options.IsValid(), and
// CanRecordSamples(problem.simulation) when options.record_trajectory (flight/simulation.h);
// throws std::invalid_argument with the reason otherwise. Everything else (no return found,
// budget exhausted, every flight failing, a stop requested) is reported in the summary.
OptimizationSummary Optimize(const Problem& problem, const OptimizerOptions& options,
                             const DispersionSpec& dispersion = {},
                             const FamilyOptions& family = {});

}  // namespace boomerang

#endif  // BOOMERANG_SEARCH_OPTIMIZER_H_
