#include "boomerang/objective/local_polish.h"

#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "boomerang/objective/jet_scalar.h"

namespace boomerang {
namespace internal {
namespace {

// The free parameters are the parameter block; the fixed ones enter the flight as constants.
// Ceres' dynamic autodiff then carries one derivative per free parameter, not one per throw
// parameter: a Jacobian with three free parameters is one flight on Jet<double, 4> instead of
// Jet<double, 8> (docs/performance.md). One functor serves the nominal residuals (sample < 0)
// and each common random sample of the robust objective, a residual block of its own so that
// Ceres evaluates the samples' flights on several threads.
struct ThrowResidual {
  const ThrowObjective* objective;
  ThrowVector<double> fixed_values;  // The whole throw; the free entries are overwritten.
  int sample;
  // Receives the nominal flight's summary (may be null). Ceres evaluates a cost function once
  // per derivative pass, and every objective here takes one pass (kStride below).
  FlightResult* flight = nullptr;

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    ThrowVector<T> full;
    for (int i = 0; i < kThrowParameterCount; ++i) full[i] = T(fixed_values[i]);
    const std::vector<ThrowParameter>& free = objective->free_parameters();
    for (size_t k = 0; k < free.size(); ++k) full[static_cast<int>(free[k])] = parameters[0][k];
    if (sample < 0) {
      objective->Residuals<T>(full, residuals, flight);
    } else {
      objective->RobustSampleResiduals<T>(full, sample, residuals);
    }
    return true;  // a failed flight carries its finite penalty: LM rejects that step
  }
};

// Derivatives kStride at a time: 4 covers the usual problems (up to four free parameters) in
// one pass, 8 covers every problem in one pass (two passes of 4 would fly the values twice).
template <int kStride>
std::unique_ptr<ceres::CostFunction> MakeCost(const ThrowResidual& residual, int num_residuals) {
  auto cost = std::make_unique<ceres::DynamicAutoDiffCostFunction<ThrowResidual, kStride>>(
      new ThrowResidual(residual));
  cost->AddParameterBlock(residual.objective->num_free());
  cost->SetNumResiduals(num_residuals);
  return cost;
}

std::unique_ptr<ceres::CostFunction> MakeThrowCost(const ThrowObjective& objective,
                                                   const std::vector<double>& free_values,
                                                   int sample, FlightResult* flight = nullptr) {
  const ThrowResidual residual{&objective, objective.FullThrow(free_values.data()), sample, flight};
  const int m = sample < 0 ? objective.num_residuals() : objective.residuals_per_sample();
  return objective.num_free() <= 4 ? MakeCost<4>(residual, m) : MakeCost<8>(residual, m);
}

// Reports each iteration and ends the solve on request, on the time limit or on an interrupt.
// It ends with SOLVER_TERMINATE_SUCCESSFULLY rather than SOLVER_ABORT: Ceres then hands back the
// last accepted point (USER_SUCCESS), where an abort would leave the parameters at the start.
class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(const std::function<bool(double)>* on_iteration, const StopCondition* stop,
                   double stop_cost, int max_consecutive_rejections)
      : on_iteration_(on_iteration),
        stop_(stop),
        stop_cost_(stop_cost),
        max_consecutive_rejections_(max_consecutive_rejections) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    // cost = 1/2 |r|^2; the miss is bounded by sqrt(2 cost).
    if (!(*on_iteration_)(std::sqrt(2.0 * summary.cost))) {
      forced_stop = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    // The time limit or an interrupt first, so that a limit that has passed is reported as such
    // even on the iteration that also reached the stop cost.
    stopped_by = stop_->Check();
    if (stopped_by != StopReason::kNone) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    if (summary.cost <= stop_cost_) {
      reached_stop_cost = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    consecutive_rejections_ = summary.step_is_successful ? 0 : consecutive_rejections_ + 1;
    if (max_consecutive_rejections_ > 0 && consecutive_rejections_ >= max_consecutive_rejections_) {
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool forced_stop = false;
  bool reached_stop_cost = false;
  StopReason stopped_by = StopReason::kNone;

 private:
  const std::function<bool(double)>* on_iteration_;
  const StopCondition* stop_;
  double stop_cost_;
  int max_consecutive_rejections_;
  int consecutive_rejections_ = 0;
};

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
  std::vector<double> free_values = start;
  for (size_t k = 0; k < free_values.size(); ++k) {
    free_values[k] =
        std::clamp(free_values[k], objective.lower_bounds()[k], objective.upper_bounds()[k]);
  }

  ceres::Problem problem;
  if (objective.num_robust_samples() > 0) {
    for (int k = 0; k < objective.num_robust_samples(); ++k) {
      problem.AddResidualBlock(MakeThrowCost(objective, free_values, k).release(), nullptr,
                               free_values.data());
    }
  } else {
    problem.AddResidualBlock(MakeThrowCost(objective, free_values, -1).release(), nullptr,
                             free_values.data());
  }
  for (size_t k = 0; k < free_values.size(); ++k) {
    const int i = static_cast<int>(k);
    problem.SetParameterLowerBound(free_values.data(), i, objective.lower_bounds()[k]);
    problem.SetParameterUpperBound(free_values.data(), i, objective.upper_bounds()[k]);
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.max_num_iterations = max_iterations;
  // PolishFunctionTolerance says why a part in 10^4, or 0.01 / sqrt(K) with K robust samples.
  const int robust_samples = objective.num_robust_samples();
  options.function_tolerance = function_tolerance.value_or(PolishFunctionTolerance(robust_samples));
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  // The nominal stage parallelises over candidates instead (num_threads 1); the robust stage
  // over its samples' residual blocks.
  options.num_threads = std::max(1, num_threads);
  // A robust objective's minimum is not zero, and near it its flights' integration noise is as
  // large as the model's predicted decrease: Levenberg-Marquardt then rejects step after step
  // while its trust region shrinks (the sport V: 14 of 18 iterations, at a part in 10^4 of the
  // cost). Three rejections in a row have cut the region by 2 x 4 x 8 = 64: the polish ends
  // there, at its last accepted point.
  const int max_consecutive_rejections = robust_samples > 0 ? kRobustMaxConsecutiveRejections : 0;
  ProgressCallback callback(&on_iteration, &stop, stop_cost, max_consecutive_rejections);
  options.callbacks.push_back(&callback);

  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  LocalPolishResult result;
  result.best = free_values;
  result.cost = summary.final_cost;
  result.evaluations = summary.num_residual_evaluations + summary.num_jacobian_evaluations;
  result.termination = summary.message;
  result.usable = summary.IsSolutionUsable();
  result.forced_stop = callback.forced_stop;
  result.reached_stop_cost = callback.reached_stop_cost;
  result.stopped_by = callback.stopped_by;
  return result;
}

void EvaluateResidualJacobian(const ThrowObjective& objective,
                              const std::vector<double>& free_values,
                              std::vector<double>* residuals, std::vector<double>* jacobian,
                              FlightResult* flight) {
  const int m = objective.num_residuals();
  const int n = objective.num_free();
  const std::unique_ptr<ceres::CostFunction> cost =
      MakeThrowCost(objective, free_values, -1, flight);
  residuals->assign(m, 0.0);
  jacobian->assign(static_cast<size_t>(m) * n, 0.0);  // row-major, as Ceres writes it
  const double* parameters[] = {free_values.data()};
  double* jacobians[] = {jacobian->data()};
  cost->Evaluate(parameters, residuals->data(), jacobians);
}

}  // namespace internal
}  // namespace boomerang
