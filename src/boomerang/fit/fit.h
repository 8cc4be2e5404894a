// `boomerang fit`'s least squares (docs/fit.md): Levenberg-Marquardt (Ceres, with bounds) on the
// observed-minus-flown residuals of every observed column, each divided by its noise, with
// exact derivatives by Jets through the integrator; then the covariance at the solution.
#ifndef BOOMERANG_FIT_FIT_H_
#define BOOMERANG_FIT_FIT_H_

#include "boomerang/fit/fit_problem.h"
#include "boomerang/fit/fit_summary.h"

namespace boomerang {

// Precondition: IsValidForFit(fit), else std::invalid_argument.
FitSummary Fit(const FitProblem& fit, const FitOptions& options = {});

}  // namespace boomerang

#endif  // BOOMERANG_FIT_FIT_H_
