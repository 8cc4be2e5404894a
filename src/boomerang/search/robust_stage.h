// The optimizer's robust stage (objective.robust, docs/dispersion.md): from the nominal answer,
// Levenberg-Marquardt on the expected squared miss over the common random samples, then, with
// robust_measure = catch_probability, on the smoothed fraction caught. Internal to the optimizer.
#ifndef BOOMERANG_SEARCH_ROBUST_STAGE_H_
#define BOOMERANG_SEARCH_ROBUST_STAGE_H_

#include "boomerang/model/problem.h"
#include "boomerang/objective/optimization_limits.h"
#include "boomerang/objective/progress_reporter.h"
#include "boomerang/options/dispersion_spec.h"
#include "boomerang/options/optimizer_options.h"
#include "boomerang/search/optimization_summary.h"

namespace boomerang::internal {

// `nominal` is the finished nominal summary of `problem` (which has objective.robust set);
// `dispersion` is the scatter the common samples are drawn from and both throws are judged by
// (precondition: IsValidForOptimization(problem, dispersion, ...)). The polish runs under
// limits.search, the judging flights and the two comparison dispersions under limits.answer.
RobustOptimum RunRobustStage(const Problem& problem, const OptimizerOptions& options,
                             const DispersionSpec& dispersion, const OptimizationSummary& nominal,
                             const OptimizationLimits& limits, ProgressReporter& reporter);

}  // namespace boomerang::internal

#endif  // BOOMERANG_SEARCH_ROBUST_STAGE_H_
