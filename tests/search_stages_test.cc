// The optimizer's two stages on their own: the global search cut back to an evaluation count,
// the starts that stop together once one reaches the stop value, the polish that ends at the
// stop cost, the robust polish that ends at its objective's sampling error, and the polish of a
// residual that is not a throw's.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "boomerang/objective/bounded_residual_polish.h"
#include "boomerang/objective/global_search.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/throw_objective.h"
#include "boomerang/search/optimizer.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// The paper model's global stage as the optimizer flies it (its default tolerance for smooth
// loads), which keeps the tests quick under the sanitizers too.
SimulationOptions GlobalStageSimulation(SimulationOptions simulation) {
  simulation.integrator_tolerance = OptimizerOptions::kSmoothLoadsGlobalStageIntegratorTolerance;
  return simulation;
}

struct SearchSetup {
  ProblemFile file = testing::LoadShippedProblemFile("paper_calm.toml");
  ThrowObjective objective{file.problem, GlobalStageSimulation(file.problem.simulation)};
  OptimizerOptions options = file.optimizer;
};

internal::GlobalSearchResult Search(const SearchSetup& s, long budget,
                                    internal::SharedStopEvaluation* shared = nullptr) {
  return internal::RunGlobalSearch(
      s.objective, s.options, s.objective.lower_bounds(), s.objective.upper_bounds(),
      s.objective.FreeValues(ToThrowVector(s.file.problem.throw_parameters)), budget,
      StopCondition{}, s.options.seed, [](double) { return true; }, shared);
}

// DIRECT is deterministic and its budget only ends it, so a search cut back to k evaluations is
// the search that was given k: the same best point, cost and history, to the bit.
TEST(GlobalSearch, ASearchCutBackToKEvaluationsIsTheSearchGivenK) {
  SearchSetup s;
  s.options.return_tolerance_m = 1e-9;  // no stop value within reach: both run to their budgets
  internal::GlobalSearchResult cut = Search(s, 300);
  ASSERT_EQ(cut.evaluations, 300);
  internal::TruncateGlobalSearch(120, &cut);
  const internal::GlobalSearchResult given = Search(s, 120);
  EXPECT_EQ(cut.evaluations, 120);
  EXPECT_EQ(cut.best, given.best);
  EXPECT_EQ(cut.best_cost, given.best_cost);
  EXPECT_EQ(cut.improvements, given.improvements);
  EXPECT_EQ(cut.termination, "another_start_returned");
}

// Two starts sharing the count: the first reaches the stop value after E evaluations and stops
// there (NLopt's stopval); the second, started afterwards, stops at E too, so the pair is what
// starts run in lock step would give, whichever ran first.
TEST(GlobalSearch, AStartThatReachesTheStopValueStopsTheOthersAtItsCount) {
  SearchSetup s;
  s.options.return_tolerance_m =
      0.2;  // a stop value that one start over the whole box reaches soon
  internal::SharedStopEvaluation shared;
  const internal::GlobalSearchResult first = Search(s, 1000, &shared);
  ASSERT_LE(first.best_cost, s.options.StopCost()) << "paper_calm returns within its budget";
  ASSERT_EQ(shared.evaluations.load(), first.evaluations);
  s.options.return_tolerance_m = 1e-9;  // the second never reaches a stop value of its own
  const internal::GlobalSearchResult second = Search(s, 1000, &shared);
  EXPECT_EQ(second.evaluations, first.evaluations);
  EXPECT_EQ(second.termination, "another_start_returned");
}

// From a throw near a return the polish ends as soon as its cost is at most the stop cost, at
// a miss of a tenth of the tolerance, and earlier than the polish that converges fully.
TEST(LocalPolish, EndsAtTheStopCost) {
  ProblemFile file = testing::LoadShippedProblemFile("paper_calm.toml");
  const OptimizationSummary answer = Optimize(file.problem, file.optimizer);
  ASSERT_EQ(answer.termination_type, TerminationType::kConverged);
  const ThrowObjective objective(file.problem, file.problem.simulation);
  std::vector<double> start = objective.FreeValues(ToThrowVector(answer.best_throw));
  start[0] += 0.2;  // 0.2 m/s off: a miss of decimetres
  const auto no_stop = [](double) { return true; };
  const internal::LocalPolishResult full =
      internal::RunLocalPolish(objective, start, 50, StopCondition{}, no_stop);
  const internal::LocalPolishResult stopped = internal::RunLocalPolish(
      objective, start, 50, StopCondition{}, no_stop, 1, file.optimizer.StopCost());
  // Levenberg-Marquardt converges quadratically to an exact return, so the full polish goes on
  // well below the stop cost and spends more evaluations getting there.
  EXPECT_TRUE(stopped.reached_stop_cost);
  EXPECT_LE(stopped.cost, file.optimizer.StopCost());
  EXPECT_LT(full.cost, stopped.cost);
  EXPECT_LT(stopped.evaluations, full.evaluations);
}

// The robust objective over K samples is an estimate with a relative sampling error of about
// 1/sqrt(K), and the robust polish stops once an iteration gains less than a hundredth of it
// (PolishFunctionTolerance). What it leaves must then be small against that error: polishing on
// from the same start to Ceres' own convergence may gain at most a tenth of it, and must cost
// more evaluations than the stop saved. A stop after too few iterations fails the first check,
// one no earlier than full convergence the second.
TEST(LocalPolish, ARobustPolishStopsWithLessThanATenthOfItsSamplingErrorLeft) {
  // The shipped example of a robust problem (its scatter, K = 8 by default).
  ProblemFile file = testing::LoadShippedProblemFile("paper_calm_dispersion.toml");
  file.problem.objective.robust = true;
  const int kSamples = file.problem.objective.robust_samples;
  const ThrowObjective objective(file.problem, file.problem.simulation, file.dispersion);
  // From the nominal answer, as the robust stage starts.
  Problem nominal = file.problem;
  nominal.objective.robust = false;
  const OptimizationSummary answer = Optimize(nominal, file.optimizer);
  ASSERT_EQ(answer.termination_type, TerminationType::kConverged);
  const std::vector<double> start = objective.FreeValues(ToThrowVector(answer.best_throw));
  const auto no_stop = [](double) { return true; };
  const internal::LocalPolishResult stopped =
      internal::RunLocalPolish(objective, start, 50, StopCondition{}, no_stop, 2);
  const internal::LocalPolishResult converged =
      internal::RunLocalPolish(objective, start, 50, StopCondition{}, no_stop, 2, 0.0, 1e-12);
  const double sampling_error = 1.0 / std::sqrt(static_cast<double>(kSamples));
  EXPECT_DOUBLE_EQ(internal::PolishFunctionTolerance(kSamples), 0.01 * sampling_error);
  EXPECT_LE(stopped.cost - converged.cost, 0.1 * sampling_error * stopped.cost)
      << stopped.termination << " / " << converged.termination;
  EXPECT_LT(stopped.evaluations, converged.evaluations)
      << stopped.termination << " / " << converged.termination;
}

// A residual that knows nothing of boomerangs, r = (x0 - 1.5, x1^2 - 1) on the box
// [0, 2] x [0.5, 5], zero at (1.5, 1): what a fit of model parameters would hand the polish in
// place of the throw's objective.
struct BoxedResidual {
  std::vector<double> lower{0.0, 0.5};
  std::vector<double> upper{2.0, 5.0};
  int num_free() const { return 2; }
  const std::vector<double>& lower_bounds() const { return lower; }
  const std::vector<double>& upper_bounds() const { return upper; }
  int num_blocks() const { return 1; }
  int block_size(int) const { return 2; }
  template <typename T>
  bool Residuals(int, const T* x, T* r) const {
    r[0] = x[0] - T(1.5);
    r[1] = x[1] * x[1] - T(1.0);
    return true;
  }
};
static_assert(internal::BoundedResidual<BoxedResidual>);

TEST(BoundedResidualPolish, PolishesAResidualThatIsNotAThrowsFromOutsideItsBox) {
  const BoxedResidual residual;
  internal::PolishSettings settings;
  // (-1, 7) is outside the box: the polish starts from its nearest point, (0, 5).
  const internal::LocalPolishResult r =
      internal::PolishBoundedResidual(residual, {-1.0, 7.0}, settings);
  ASSERT_TRUE(r.usable) << r.termination;
  // The coordinates do not interact: x0 is linear and x1 Newton's iteration for x1^2 = 1, both
  // quadratic near the zero, which the polish follows until the cost reaches the stop cost (0,
  // where it ends today) or a step is below 1e-12 of |x| (parameter_tolerance): the step before
  // the last then left an error of about its own square, far below 1e-9.
  EXPECT_NEAR(r.best[0], 1.5, 1e-9);
  EXPECT_NEAR(r.best[1], 1.0, 1e-9);
  // The cost is 1/2 |r|^2 with |r| = |x0 - 1.5| + 2 |x1 - 1| < 3e-9 by the bounds above.
  EXPECT_LT(r.cost, 5e-18);
}

TEST(BoundedResidualPolish, TheJacobianIsTheResidualsExactDerivative) {
  const BoxedResidual residual;
  std::vector<double> residuals, jacobian;
  internal::EvaluateBoundedResidualJacobian(residual, {1.0, 2.0}, &residuals, &jacobian);
  // Automatic differentiation of polynomials is exact: d r0 = (1, 0), d r1 = (0, 2 x1).
  EXPECT_EQ(residuals, (std::vector<double>{-0.5, 3.0}));
  EXPECT_EQ(jacobian, (std::vector<double>{1.0, 0.0, 0.0, 4.0}));
}

}  // namespace
}  // namespace boomerang
