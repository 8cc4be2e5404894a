#include "boomerang/local_polish.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "boomerang/jet_scalar.h"

namespace boomerang {
namespace internal {
namespace {

// The whole throw vector is the parameter block; fixed parameters are held by a SubsetManifold,
// so they never move and the Jet size is the same (8) for every problem.
struct ThrowResidual {
  explicit ThrowResidual(const ThrowObjective* throw_objective) : objective(throw_objective) {}

  template <typename T>
  bool operator()(const T* const throw_values, T* residuals) const {
    ThrowVector<T> full;
    for (int i = 0; i < kThrowParameterCount; ++i) full[i] = throw_values[i];
    objective->Residuals<T>(full, residuals);
    return true;  // a failed flight carries its finite penalty: LM rejects that step
  }

  const ThrowObjective* objective;
};

using ThrowCost = ceres::AutoDiffCostFunction<ThrowResidual, ceres::DYNAMIC, kThrowParameterCount>;

// One common random sample of the robust objective: a residual block of its own, so that Ceres
// evaluates the samples' flights on several threads.
struct RobustSampleResidual {
  RobustSampleResidual(const ThrowObjective* throw_objective, int sample_index)
      : objective(throw_objective), sample(sample_index) {}

  template <typename T>
  bool operator()(const T* const throw_values, T* residuals) const {
    ThrowVector<T> full;
    for (int i = 0; i < kThrowParameterCount; ++i) full[i] = throw_values[i];
    objective->RobustSampleResiduals<T>(full, sample, residuals);
    return true;
  }

  const ThrowObjective* objective;
  int sample;
};

using RobustSampleCost =
    ceres::AutoDiffCostFunction<RobustSampleResidual, ceres::DYNAMIC, kThrowParameterCount>;

class ProgressCallback : public ceres::IterationCallback {
 public:
  explicit ProgressCallback(const std::function<bool(double)>* on_iteration)
      : on_iteration_(on_iteration) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    // cost = 1/2 |r|^2; the miss is bounded by sqrt(2 cost).
    if (!(*on_iteration_)(std::sqrt(2.0 * summary.cost))) {
      forced_stop = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool forced_stop = false;

 private:
  const std::function<bool(double)>* on_iteration_;
};

}  // namespace

LocalPolishResult RunLocalPolish(const ThrowObjective& objective, const std::vector<double>& start,
                                 int max_iterations, double max_time_s,
                                 const std::function<bool(double)>& on_iteration, int num_threads) {
  ThrowVector<double> full = objective.FullThrow(start.data());
  const std::vector<ThrowParameter>& free = objective.free_parameters();
  for (size_t k = 0; k < free.size(); ++k) {
    double& v = full[static_cast<int>(free[k])];
    v = std::clamp(v, objective.lower_bounds()[k], objective.upper_bounds()[k]);
  }

  ceres::Problem problem;
  if (objective.num_robust_samples() > 0) {
    for (int k = 0; k < objective.num_robust_samples(); ++k) {
      problem.AddResidualBlock(new RobustSampleCost(new RobustSampleResidual(&objective, k),
                                                    objective.residuals_per_sample()),
                               nullptr, full.data());
    }
  } else {
    auto* cost = new ThrowCost(new ThrowResidual(&objective), objective.num_residuals());
    problem.AddResidualBlock(cost, nullptr, full.data());
  }
  std::vector<int> fixed;
  for (int i = 0; i < kThrowParameterCount; ++i) {
    if (std::find(free.begin(), free.end(), static_cast<ThrowParameter>(i)) == free.end()) {
      fixed.push_back(i);
    }
  }
  if (!fixed.empty()) {
    problem.SetManifold(full.data(), new ceres::SubsetManifold(kThrowParameterCount, fixed));
  }
  for (size_t k = 0; k < free.size(); ++k) {
    const int i = static_cast<int>(free[k]);
    problem.SetParameterLowerBound(full.data(), i, objective.lower_bounds()[k]);
    problem.SetParameterUpperBound(full.data(), i, objective.upper_bounds()[k]);
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.max_num_iterations = max_iterations;
  options.max_solver_time_in_seconds = std::max(max_time_s, 1e-3);
  // An exact return has zero residual: let LM converge quadratically all the way.
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  // The nominal stage parallelises over candidates instead (num_threads 1); the robust stage
  // over its samples' residual blocks.
  options.num_threads = std::max(1, num_threads);
  ProgressCallback callback(&on_iteration);
  options.callbacks.push_back(&callback);

  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  LocalPolishResult result;
  result.best = objective.FreeValues(full);
  result.cost = summary.final_cost;
  result.evaluations = summary.num_residual_evaluations + summary.num_jacobian_evaluations;
  result.termination = summary.message;
  result.usable = summary.IsSolutionUsable();
  result.forced_stop = callback.forced_stop;
  return result;
}

void EvaluateResidualJacobian(const ThrowObjective& objective,
                              const std::vector<double>& free_values,
                              std::vector<double>* residuals, std::vector<double>* jacobian) {
  const int m = objective.num_residuals();
  const int n = objective.num_free();
  ThrowVector<double> full = objective.FullThrow(free_values.data());
  ThrowCost cost(new ThrowResidual(&objective), m);
  std::vector<double> full_jacobian(static_cast<size_t>(m) * kThrowParameterCount);
  residuals->assign(m, 0.0);
  const double* parameters[] = {full.data()};
  double* jacobians[] = {full_jacobian.data()};
  cost.Evaluate(parameters, residuals->data(), jacobians);
  jacobian->assign(static_cast<size_t>(m) * n, 0.0);
  for (int r = 0; r < m; ++r) {
    for (int k = 0; k < n; ++k) {
      (*jacobian)[r * n + k] = full_jacobian[r * kThrowParameterCount +
                                             static_cast<int>(objective.free_parameters()[k])];
    }
  }
}

}  // namespace internal
}  // namespace boomerang
