#include "boomerang/objective/local_polish.h"

#include <algorithm>
#include <cmath>

#include "boomerang/objective/bounded_residual_polish.h"

namespace boomerang {
namespace internal {
namespace {

// The throw's objective as a BoundedResidual. The free parameters are the parameter block; the
// fixed ones enter the flight as constants. Ceres' dynamic autodiff then carries one derivative
// per free parameter, not one per throw parameter: a Jacobian with three free parameters is one
// flight on Jet<double, 4> instead of Jet<double, 8> (docs/performance.md). The nominal residuals
// are one block; a robust objective's common random samples are a block each, so that Ceres
// evaluates the samples' flights on several threads.
class ThrowResidualBlocks {
 public:
  // `flight` receives the nominal flight's summary from an evaluation of all the residuals (may
  // be null). Ceres evaluates a cost function once per derivative pass, and every objective here
  // takes one pass (MakeCost's strides).
  ThrowResidualBlocks(const ThrowObjective& objective, const std::vector<double>& free_values,
                      FlightResult* flight = nullptr)
      : objective_(&objective),
        fixed_values_(objective.FullThrow(free_values.data())),
        flight_(flight) {}

  int num_free() const { return objective_->num_free(); }
  const std::vector<double>& lower_bounds() const { return objective_->lower_bounds(); }
  const std::vector<double>& upper_bounds() const { return objective_->upper_bounds(); }
  int num_blocks() const { return robust() ? objective_->num_robust_samples() : 1; }
  int block_size(int block) const {
    return block == kAllResidualBlocks || !robust() ? objective_->num_residuals()
                                                    : objective_->residuals_per_sample();
  }

  template <typename T>
  bool Residuals(int block, const T* free_values, T* residuals) const {
    ThrowVector<T> full;
    for (int i = 0; i < kThrowParameterCount; ++i) full[i] = T(fixed_values_[i]);
    const std::vector<ThrowParameter>& free = objective_->free_parameters();
    for (size_t k = 0; k < free.size(); ++k) full[static_cast<int>(free[k])] = free_values[k];
    if (block == kAllResidualBlocks || !robust()) {
      return objective_->Residuals<T>(full, residuals, flight_);
    }
    return objective_->RobustSampleResiduals<T>(full, block, residuals);
  }

 private:
  bool robust() const { return objective_->num_robust_samples() > 0; }

  const ThrowObjective* objective_;
  ThrowVector<double> fixed_values_;  // The whole throw; the free entries are overwritten.
  FlightResult* flight_;
};
static_assert(BoundedResidual<ThrowResidualBlocks>);

constexpr int kRobustMaxConsecutiveRejections = 3;
constexpr double kNominalFunctionTolerance = 1e-4;
constexpr double kRobustShareOfSamplingError = 0.01;

}  // namespace

double PolishFunctionTolerance(int robust_samples) {
  if (robust_samples <= 0) return kNominalFunctionTolerance;
  return std::max(kNominalFunctionTolerance,
                  kRobustShareOfSamplingError / std::sqrt(static_cast<double>(robust_samples)));
}

LocalPolishResult RunLocalPolish(const ThrowObjective& objective, const std::vector<double>& start,
                                 int max_iterations, const StopCondition& stop,
                                 const std::function<bool(double)>& on_iteration, int num_threads,
                                 double stop_cost, std::optional<double> function_tolerance) {
  PolishSettings settings;
  settings.max_iterations = max_iterations;
  settings.stop = stop;
  settings.on_iteration = on_iteration;
  // The nominal stage parallelises over candidates instead (num_threads 1); the robust stage
  // over its samples' residual blocks.
  settings.num_threads = num_threads;
  settings.stop_cost = stop_cost;
  // PolishFunctionTolerance says why a part in 10^4, or 0.01 / sqrt(K) with K robust samples.
  const int robust_samples = objective.num_robust_samples();
  settings.function_tolerance =
      function_tolerance.value_or(PolishFunctionTolerance(robust_samples));
  // A robust objective's minimum is not zero, and near it its flights' integration noise is as
  // large as the model's predicted decrease: Levenberg-Marquardt then rejects step after step
  // while its trust region shrinks (the sport V: 14 of 18 iterations, at a part in 10^4 of the
  // cost). Three rejections in a row have cut the region by 2 x 4 x 8 = 64: the polish ends
  // there, at its last accepted point.
  settings.max_consecutive_rejections = robust_samples > 0 ? kRobustMaxConsecutiveRejections : 0;
  return PolishBoundedResidual(ThrowResidualBlocks(objective, start), start, settings);
}

void EvaluateResidualJacobian(const ThrowObjective& objective,
                              const std::vector<double>& free_values,
                              std::vector<double>* residuals, std::vector<double>* jacobian,
                              FlightResult* flight) {
  EvaluateBoundedResidualJacobian(ThrowResidualBlocks(objective, free_values, flight), free_values,
                                  residuals, jacobian);
}

}  // namespace internal
}  // namespace boomerang
