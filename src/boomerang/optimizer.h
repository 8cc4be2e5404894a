// The launch-condition optimizer: how to throw a given boomerang in given air so that it comes
// back to the catch point. A global NLopt search over the free throw parameters finds the basin,
// Ceres polishes each candidate as a least-squares problem on the miss vector with exact
// Jacobians, and the best is flown again with the problem's own integrator settings.
#ifndef BOOMERANG_OPTIMIZER_H_
#define BOOMERANG_OPTIMIZER_H_

#include "boomerang/optimization_summary.h"
#include "boomerang/optimizer_options.h"
#include "boomerang/problem.h"

namespace boomerang {

// Why a problem cannot be optimized: IsValid(problem) fails, no parameter is free, bounds are
// not finite or not lower < upper, a free parameter has no effect (layover, spin phase or pitch
// with attitude_zxz), or a constraint is not finite. A [throw] value outside its bounds is not
// an error: the search starts from the nearest point of the box.
bool IsValidForOptimization(const Problem& problem, std::string* error);

// Preconditions: IsValidForOptimization(problem) and options.IsValid(); throws
// std::invalid_argument with the reason otherwise. Everything else (no return found, budget
// exhausted, every flight failing, a stop requested) is reported in the summary.
OptimizationSummary Optimize(const Problem& problem, const OptimizerOptions& options);

}  // namespace boomerang

#endif  // BOOMERANG_OPTIMIZER_H_
