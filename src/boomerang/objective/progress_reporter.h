// Serialises the optimizer's progress reports from its worker threads and remembers a stop
// request. Internal to the optimizer.
#ifndef BOOMERANG_OBJECTIVE_PROGRESS_REPORTER_H_
#define BOOMERANG_OBJECTIVE_PROGRESS_REPORTER_H_

#include <algorithm>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

#include "boomerang/objective/optimization_limits.h"
#include "boomerang/options/optimizer_options.h"

namespace boomerang::internal {

class ProgressReporter {
 public:
  ProgressReporter(const OptimizerOptions& options, const OptimizationLimits& limits)
      : callback_(options.progress), limits_(limits) {}

  // Returns false once a stop was requested (by the callback, now or before).
  bool Report(OptimizerStage stage, long evaluations, double best_miss) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return false;
    if (callback_) {
      // The local stage polishes several candidates at once and each reports its own miss: the
      // observer is promised the best so far over all of them.
      auto it = best_by_stage_.find(stage);
      if (it == best_by_stage_.end()) it = best_by_stage_.emplace(stage, best_miss).first;
      it->second = std::min(it->second, best_miss);
      const OptimizationProgress p{stage, evaluations, it->second, limits_.ElapsedSeconds()};
      if (!callback_(p)) stopped_ = true;
    }
    return !stopped_;
  }
  bool stopped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopped_;
  }

 private:
  std::function<bool(const OptimizationProgress&)> callback_;
  const OptimizationLimits& limits_;
  std::mutex mutex_;
  bool stopped_ = false;
  std::map<OptimizerStage, double> best_by_stage_;
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_PROGRESS_REPORTER_H_
