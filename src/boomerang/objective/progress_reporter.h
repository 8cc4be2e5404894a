// Serialises a run's progress reports from its worker threads and remembers a stop request: the
// optimizer's (OptimizationProgress) and the family's (FamilyProgress) share it. Internal.
#ifndef BOOMERANG_OBJECTIVE_PROGRESS_REPORTER_H_
#define BOOMERANG_OBJECTIVE_PROGRESS_REPORTER_H_

#include <algorithm>
#include <functional>
#include <map>
#include <mutex>
#include <utility>

#include "boomerang/objective/optimization_limits.h"
#include "boomerang/options/optimizer_options.h"

namespace boomerang::internal {

template <typename Progress>
class SerialProgress {
 public:
  explicit SerialProgress(std::function<bool(const Progress&)> callback)
      : callback_(std::move(callback)) {}

  // Hands make_progress() to the callback (both under the lock, never concurrently; neither when
  // there is no callback). Returns false once a stop was requested (by the callback, now or
  // before).
  template <typename MakeProgress>
  bool Report(const MakeProgress& make_progress) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return false;
    if (callback_ && !callback_(make_progress())) stopped_ = true;
    return !stopped_;
  }
  bool stopped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopped_;
  }

 private:
  std::function<bool(const Progress&)> callback_;
  std::mutex mutex_;
  bool stopped_ = false;
};

// The optimizer's.
class ProgressReporter {
 public:
  ProgressReporter(const OptimizerOptions& options, const OptimizationLimits& limits)
      : serial_(options.progress), limits_(limits) {}

  // Returns false once a stop was requested (by the callback, now or before).
  bool Report(OptimizerStage stage, long evaluations, double best_miss) {
    return serial_.Report([&] {
      // The local stage polishes several candidates at once and each reports its own miss: the
      // observer is promised the best so far over all of them.
      auto it = best_by_stage_.find(stage);
      if (it == best_by_stage_.end()) it = best_by_stage_.emplace(stage, best_miss).first;
      it->second = std::min(it->second, best_miss);
      return OptimizationProgress{stage, evaluations, it->second, limits_.ElapsedSeconds()};
    });
  }
  bool stopped() { return serial_.stopped(); }

 private:
  SerialProgress<OptimizationProgress> serial_;
  const OptimizationLimits& limits_;
  std::map<OptimizerStage, double> best_by_stage_;  // guarded by serial_'s lock
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_PROGRESS_REPORTER_H_
