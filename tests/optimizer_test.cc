// The launch-condition optimizer: it finds returning throws, says so honestly when there are
// none, keeps fixed parameters fixed, is deterministic, and its Jacobians are exact.
#include "boomerang/search/optimizer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "boomerang/core/units.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/throw_objective.h"
#include "jacobian_check.h"
#include "simulated_clock.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// A small problem built in code: the paper's boomerang, three free parameters.
Problem ThreeParameterProblem() {
  Problem p;
  p.throw_parameters.speed = 25.0;
  p.throw_parameters.elevation = DegreesToRadians(10.0);
  p.throw_parameters.layover = DegreesToRadians(70.0);
  p.throw_parameters.spin_rate = RevPerSecondToRadPerSecond(10.0);
  p.throw_parameters.pitch = DegreesToRadians(1.5);
  p.throw_parameters.spin_phase = DegreesToRadians(-20.0);
  auto& b = p.optimization.bounds;
  b[static_cast<int>(ThrowParameter::kSpeed)] = ParameterBounds{10.0, 35.0};
  b[static_cast<int>(ThrowParameter::kElevation)] = ParameterBounds{0.0, DegreesToRadians(40.0)};
  b[static_cast<int>(ThrowParameter::kLayover)] = ParameterBounds{0.0, DegreesToRadians(90.0)};
  return p;
}

TEST(OptimizerOptions, DefaultsAreValidAndBadValuesAreNamed) {
  std::string error;
  EXPECT_TRUE(OptimizerOptions().IsValid(&error)) << error;
  OptimizerOptions o;
  o.return_tolerance_m = -1.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("tolerance"), std::string::npos);
  o = OptimizerOptions();
  o.max_evaluations = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_evaluations"), std::string::npos);
}

TEST(Optimizer, MisuseThrowsWithTheDocumentedPrecondition) {
  Problem p = ThreeParameterProblem();
  p.optimization.bounds = {};
  EXPECT_THROW(Optimize(p, OptimizerOptions()), std::invalid_argument);
  std::string error;
  EXPECT_FALSE(IsValidForOptimization(p, DispersionSpec{}, FamilyOptions{}, &error));
  EXPECT_NE(error.find("optimize.bounds"), std::string::npos) << error;
  p = ThreeParameterProblem();
  p.optimization.bounds[static_cast<int>(ThrowParameter::kSpeed)] = ParameterBounds{20.0, 20.0};
  EXPECT_FALSE(IsValidForOptimization(p, DispersionSpec{}, FamilyOptions{}, &error));
  EXPECT_NE(error.find("lower < upper"), std::string::npos) << error;
}

// The README's default problem: the re-simulated miss is within the tolerance and the outbound
// leg reaches min_range. The reported miss is, to the bit, that of the answer flown again by the
// same Simulate with the file's own integrator settings: a check that the summary reports the
// flight it judged, not an independent check of that flight's accuracy.
TEST(Optimizer, FindsAReturningThrowForThePapersBoomerangInCalmAir) {
  const ProblemFile file = testing::LoadShippedProblemFile("paper_calm.toml");
  const Problem& problem = file.problem;
  const OptimizationSummary s = Optimize(problem, file.optimizer);
  ASSERT_EQ(s.termination_type, TerminationType::kConverged) << s.FullReport();
  EXPECT_LE(s.miss_distance, file.optimizer.return_tolerance_m);
  EXPECT_GE(s.flight.outbound_range, problem.optimization.min_range);
  EXPECT_EQ(s.flight.return_point.kind, ReturnKind::kClosestApproach);
  Problem check = problem;
  check.throw_parameters = s.best_throw;
  const FlightResult flown_again = Simulate(check);
  EXPECT_EQ(flown_again.return_point.miss_distance, s.miss_distance);
  EXPECT_GT(s.global_evaluations, 0);
  EXPECT_FALSE(s.history.empty());
  for (size_t i = 1; i < s.history.size(); ++i) {
    if (s.history[i].stage == s.history[i - 1].stage) {
      EXPECT_LE(s.history[i].best_miss, s.history[i - 1].best_miss) << "the best only improves";
    }
  }
  EXPECT_NE(s.BriefReport().find("converged"), std::string::npos);
  EXPECT_NE(s.FullReport().find("*speed"), std::string::npos) << s.FullReport();
}

// By default the catch point is the release point, so with a free release height the target
// moves with it: the miss the search drives to zero is the one reported.
TEST(Optimizer, TheDefaultCatchPointFollowsAFreeReleaseHeight) {
  const ProblemFile file = testing::LoadShippedProblemFile(
      "paper_calm.toml", {"optimize.bounds.release_height=[1.0, 2.0]"});
  const Problem& problem = file.problem;
  const OptimizationSummary s = Optimize(problem, file.optimizer);
  ASSERT_EQ(s.termination_type, TerminationType::kConverged) << s.FullReport();
  EXPECT_LE(s.miss_distance, file.optimizer.return_tolerance_m);
  EXPECT_EQ(s.problem.CatchPoint()(2), s.best_throw.release_height);
  EXPECT_NE(s.best_throw.release_height, problem.throw_parameters.release_height);
}

// Every value of the throw not listed in the bounds is the [throw] value, bit for bit.
TEST(Optimizer, FixedParametersStayExactlyFixed) {
  const Problem problem = ThreeParameterProblem();
  OptimizerOptions options = testing::WithoutTimeLimit();
  options.max_evaluations = 200;
  const OptimizationSummary s = Optimize(problem, options);
  const ThrowParameters& in = problem.throw_parameters;
  const ThrowParameters& out = s.best_throw;
  EXPECT_EQ(out.release_height, in.release_height);
  EXPECT_EQ(out.azimuth, in.azimuth);
  EXPECT_EQ(out.spin_rate, in.spin_rate);
  EXPECT_EQ(out.spin_phase, in.spin_phase);
  EXPECT_EQ(out.pitch, in.pitch);
  // The free ones moved, within their bounds.
  const auto& b = problem.optimization.bounds;
  EXPECT_GE(out.speed, b[static_cast<int>(ThrowParameter::kSpeed)]->lower);
  EXPECT_LE(out.speed, b[static_cast<int>(ThrowParameter::kSpeed)]->upper);
  EXPECT_NE(out.speed, in.speed);
}

// With averaged_global_stage the global stage searches with the averaged model, but the answer is
// judged by the problem's own blade elements: the reported flight is exactly the blade-element
// flight of the best throw, and the search's cost differs from the report's because the models
// differ.
TEST(Optimizer, AnAveragedGlobalStageIsJudgedByTheBladeElements) {
  Problem problem = testing::AzumaVShapeProblem();
  problem.simulation.max_time = 8.0;
  problem.optimization.bounds[static_cast<int>(ThrowParameter::kLayover)] =
      ParameterBounds{DegreesToRadians(0.0), DegreesToRadians(40.0)};
  problem.optimization.bounds[static_cast<int>(ThrowParameter::kElevation)] =
      ParameterBounds{DegreesToRadians(-5.0), DegreesToRadians(20.0)};
  OptimizerOptions options = testing::WithoutTimeLimit();
  options.max_evaluations = 40;
  options.local = LocalStage::kNone;
  options.averaged_global_stage = true;
  const OptimizationSummary s = Optimize(problem, options);
  Problem flown = problem;
  flown.throw_parameters = s.best_throw;
  const FlightResult blade = Simulate(flown);
  EXPECT_EQ(s.flight.return_point.position, blade.return_point.position);
  EXPECT_EQ(s.miss_distance, blade.return_point.miss_distance);
  flown.aerodynamics.model = AerodynamicModel::kAveraged;
  EXPECT_NE(Simulate(flown).return_point.position, blade.return_point.position);
}

// Same seed, same answer; and the answer does not depend on the number of threads.
TEST(Optimizer, IsDeterministicForAGivenSeedWhateverTheThreads) {
  const Problem problem = ThreeParameterProblem();
  OptimizerOptions options = testing::WithoutTimeLimit();
  options.global_algorithm = GlobalAlgorithm::kCrs2Lm;
  options.max_evaluations = 200;
  options.seed = 42;
  const OptimizationSummary a = Optimize(problem, options);
  const OptimizationSummary b = Optimize(problem, options);
  options.num_threads = 1;
  const OptimizationSummary c = Optimize(problem, options);
  EXPECT_EQ(ToThrowVector(a.best_throw), ToThrowVector(b.best_throw));
  EXPECT_EQ(ToThrowVector(a.best_throw), ToThrowVector(c.best_throw));
  EXPECT_EQ(a.miss_distance, c.miss_distance);
  EXPECT_EQ(a.global_evaluations, c.global_evaluations);
}

TEST(Optimizer, EveryListedGlobalAlgorithmRuns) {
  const Problem problem = ThreeParameterProblem();
  for (std::string_view name : GlobalAlgorithmNames()) {
    OptimizerOptions options = testing::WithoutTimeLimit();
    ASSERT_TRUE(StringToGlobalAlgorithm(name, &options.global_algorithm));
    options.max_evaluations = 60;
    options.local = LocalStage::kNone;
    const OptimizationSummary s = Optimize(problem, options);
    EXPECT_NE(s.termination_type, TerminationType::kFailure) << name << ": " << s.message;
    EXPECT_TRUE(std::isfinite(s.miss_distance)) << name;
    if (options.global_algorithm != GlobalAlgorithm::kNone) {
      EXPECT_GT(s.global_evaluations, 0) << name;
      EXPECT_LE(s.global_evaluations, options.max_evaluations) << name;
    }
  }
}

// Without air the horizontal velocity is constant: a throw that goes 10 m out cannot come back.
TEST(Optimizer, AnUnanswerableProblemIsAnAnswerWithAReason) {
  const ProblemFile file = testing::LoadShippedProblemFile("vacuum_no_return.toml");
  const Problem& problem = file.problem;
  const OptimizationSummary s = Optimize(problem, file.optimizer);
  EXPECT_EQ(s.termination_type, TerminationType::kNoConvergence);
  EXPECT_FALSE(s.IsConverged());
  EXPECT_GT(s.miss_distance, file.optimizer.return_tolerance_m);
  EXPECT_NE(s.message.find("no returning throw"), std::string::npos) << s.message;
  EXPECT_TRUE(std::isfinite(s.miss_distance));
}

TEST(Optimizer, AProgressCallbackCanStopTheSearch) {
  const Problem problem = ThreeParameterProblem();
  OptimizerOptions options = testing::WithoutTimeLimit();
  long calls = 0;
  options.progress = [&](const OptimizationProgress& p) {
    EXPECT_TRUE(p.stage == OptimizerStage::kGlobal || p.stage == OptimizerStage::kLocal);
    return ++calls < 25;
  };
  const OptimizationSummary s = Optimize(problem, options);
  EXPECT_EQ(s.termination_type, TerminationType::kForcedStop) << s.message;
  EXPECT_LT(s.global_evaluations, 40);
}

// Time limits, on a simulated clock (tests/simulated_clock.h): how a limit binds then depends on
// the work done, never on the machine's speed or load.

// max_time_s passing after the polish has reached the tolerance does not turn a returning throw
// into a failure: the searches stop at kSearchShareOfTimeLimit of the limit, and the answer's
// flights, which still have the rest, judge it; the summary says that the limit ended the search.
// The progress callback moves the clock past the searches' share at the polish's first report
// within the tolerance.
TEST(Optimizer, ATimeLimitAfterTheToleranceIsReachedStillGivesTheAnswer) {
  ProblemFile file = testing::LoadShippedProblemFile("paper_calm.toml");
  Problem& problem = file.problem;
  const OptimizationSummary exact = Optimize(problem, file.optimizer);
  ASSERT_EQ(exact.termination_type, TerminationType::kConverged) << exact.FullReport();
  EXPECT_FALSE(exact.time_limit_reached);
  EXPECT_EQ(exact.TimeLimitNote(), "");

  problem.throw_parameters = exact.best_throw;
  testing::SimulatedClock clock;  // still, but for the callback's jump
  OptimizerOptions options = file.optimizer;
  options.global_algorithm = GlobalAlgorithm::kNone;
  options.max_time_s = 10.0;
  options.clock = &clock;
  bool held = false;
  options.progress = [&](const OptimizationProgress& p) {
    if (p.stage == OptimizerStage::kLocal && !held && p.best_miss <= options.return_tolerance_m) {
      held = true;
      clock.Advance(0.5 * (1.0 + OptimizerOptions::kSearchShareOfTimeLimit) * options.max_time_s);
    }
    return true;
  };
  const OptimizationSummary s = Optimize(problem, options);
  ASSERT_TRUE(held) << "the polish never reported a miss within the tolerance";
  EXPECT_EQ(s.termination_type, TerminationType::kConverged) << s.FullReport();
  EXPECT_LE(s.miss_distance, options.return_tolerance_m);
  EXPECT_TRUE(s.time_limit_reached);
  EXPECT_EQ(s.flight.end_reason, FlightEndReason::kLanded) << "the answer's flight is whole";
  EXPECT_LT(s.wall_time_s, options.max_time_s);
  EXPECT_NE(s.TimeLimitNote().find("max_time_s"), std::string::npos);
  EXPECT_NE(s.FullReport().find("max_time_s"), std::string::npos) << s.FullReport();
}

// The limit holds as a whole, the answer's own flights included: a search whose flights take
// longer than the share left for the answer ends at the limit, with a reason, and the flights
// still running then were cut. Every reading of the clock advances it one step, and every flight
// reads it every FlightRunOptions::kStopCheckInterval steps, so after the limit each flight in
// progress reads it once more, and the summary once: the bound below.
TEST(Optimizer, TheTimeLimitHoldsForTheAnswersFlightsToo) {
  ProblemFile file = testing::LoadShippedProblemFile("paper_calm.toml");
  Problem& problem = file.problem;
  problem.simulation.integrator_tolerance = 1e-12;  // flights of many check intervals
  constexpr double kStep = 1e-3;                    // [s] per reading
  testing::SimulatedClock clock(kStep);
  OptimizerOptions options = file.optimizer;
  options.max_time_s = 0.05;  // a few flights
  options.num_threads = 1;
  options.clock = &clock;
  const OptimizationSummary s = Optimize(problem, options);
  EXPECT_TRUE(s.time_limit_reached) << s.FullReport();
  EXPECT_EQ(s.termination_type, TerminationType::kNoConvergence) << s.FullReport();
  EXPECT_NE(s.message.find("max_time_s"), std::string::npos) << s.message;
  EXPECT_LE(s.wall_time_s, options.max_time_s + (options.num_starts + 3) * kStep);
  EXPECT_EQ(s.flight.end_reason, FlightEndReason::kDeadlinePassed) << s.flight.Message();
}

// A limit shorter than any stage is said in the summary, whatever the search found.
TEST(Optimizer, ABindingTimeLimitIsReported) {
  const ProblemFile file = testing::LoadShippedProblemFile("paper_calm.toml");
  const Problem& problem = file.problem;
  testing::SimulatedClock clock(1.0);  // a second per reading
  OptimizerOptions options = file.optimizer;
  options.max_time_s = 0.5;  // already past at the first reading
  options.clock = &clock;
  const OptimizationSummary s = Optimize(problem, options);
  EXPECT_TRUE(s.time_limit_reached) << s.FullReport();
  EXPECT_NE(s.FullReport().find("max_time_s"), std::string::npos);
}

// Ctrl-C (the interrupt flag) stops the search where it is; the best throw so far is judged and
// flown whole and reported as interrupted. The flag is raised after a fixed number of global
// evaluations on one thread, so the stop comes at the same point on every machine.
TEST(Optimizer, AnInterruptStopsTheSearchAndKeepsTheBestThrowSoFar) {
  const ProblemFile file = testing::LoadShippedProblemFile("paper_calm.toml");
  const Problem& problem = file.problem;
  std::atomic<bool> interrupt{false};
  OptimizerOptions options = file.optimizer;
  options.num_threads = 1;
  options.interrupt = &interrupt;
  long reports = 0;
  options.progress = [&](const OptimizationProgress& p) {
    if (p.stage == OptimizerStage::kGlobal && ++reports == 40) interrupt = true;
    return true;
  };
  const OptimizationSummary s = Optimize(problem, options);
  EXPECT_EQ(s.termination_type, TerminationType::kInterrupted) << s.FullReport();
  EXPECT_FALSE(s.IsConverged());
  EXPECT_NE(s.message.find("interrupted"), std::string::npos) << s.message;
  // The stop came within one evaluation per start of the flag, long before the budget.
  EXPECT_LE(s.global_evaluations, 40 + options.num_starts);
  EXPECT_EQ(s.local_evaluations, 0) << "no polish starts after an interrupt";
  EXPECT_TRUE(s.flight.IsPhysical()) << s.flight.Message();
  EXPECT_TRUE(std::isfinite(s.miss_distance));
  EXPECT_EQ(ToString(s.termination_type), "interrupted");
}

TEST(OptimizerOptions, EveryGlobalStartNeedsAnEvaluation) {
  OptimizerOptions o = testing::WithoutTimeLimit();
  o.max_evaluations = 1;
  o.num_starts = 4;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_evaluations = 1 is fewer than num_starts = 4"), std::string::npos)
      << error;
  o.max_evaluations = 4;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.max_evaluations = 1;
  o.global_algorithm = GlobalAlgorithm::kNone;  // no global stage: the budget is not spent
  EXPECT_TRUE(o.IsValid(&error)) << error;
}

// The objective is finite for absurd throws too (no spin, no speed, 100 m/s, spin backwards).
TEST(ThrowObjective, IsFiniteForAbsurdThrows) {
  Problem p = ThreeParameterProblem();
  p.optimization.bounds[static_cast<int>(ThrowParameter::kSpinRate)] = ParameterBounds{-700, 700};
  p.optimization.bounds[static_cast<int>(ThrowParameter::kSpeed)] = ParameterBounds{0.0, 100.0};
  const ThrowObjective objective(p, p.simulation);
  // Free order: speed, elevation, layover, spin.
  for (const std::vector<double>& x : std::vector<std::vector<double>>{{0.0, 0.0, 0.0, 0.0},
                                                                       {100.0, 1.5, 1.5, 700.0},
                                                                       {25.0, -1.0, 0.3, -60.0},
                                                                       {0.0, 1.5, 0.0, 600.0}}) {
    const ObjectiveEvaluation e = objective.Evaluate(x.data());
    for (double r : e.residuals) EXPECT_TRUE(std::isfinite(r));
    EXPECT_TRUE(std::isfinite(e.cost));
  }
}

// The autodiff Jacobian against central differences (jacobian_check.h has the bound), checked at
// a throw that comes back past the hand (the return time t* is a root of (P - C)·V, so its
// derivative enters through the implicit function theorem) and at one that lands first (t* is
// the root of Z = 0).
void ExpectJacobianMatchesCentralDifferences(const Problem& p, ReturnKind expected_kind) {
  const ThrowObjective objective(p, p.simulation);
  const std::vector<double> x = objective.FreeValues(ToThrowVector(p.throw_parameters));
  const ObjectiveEvaluation at_x = objective.Evaluate(x.data());
  ASSERT_EQ(at_x.return_kind, expected_kind);
  ASSERT_GT(std::abs(at_x.residuals[4]), 0.0) << "the max_height hinge should be active";
  std::vector<double> residuals;
  testing::CheckedJacobian(objective, x, expected_kind, &residuals);
  // The Jet run takes the double run's steps; only rounding differs (the SIMD summation order),
  // accumulated over a few thousand steps: below 1e-12 relative.
  for (int i = 0; i < objective.num_residuals(); ++i) {
    EXPECT_NEAR(residuals[i], at_x.residuals[i], 1e-12 * (1.0 + std::abs(at_x.residuals[i])));
  }
}

Problem JacobianProblem() {
  Problem p = ThreeParameterProblem();
  p.simulation.integrator_tolerance = 1e-12;
  p.optimization.bounds[static_cast<int>(ThrowParameter::kAzimuth)] = ParameterBounds{-1.0, 1.0};
  p.optimization.bounds[static_cast<int>(ThrowParameter::kSpinRate)] = ParameterBounds{30, 100};
  p.optimization.max_height = 5.0;  // active: the hinge residual and its derivative are non-zero
  return p;
}

TEST(ThrowObjective, AutodiffJacobianMatchesCentralDifferencesAtAClosestApproach) {
  Problem p = JacobianProblem();
  p.throw_parameters.speed = 14.0;
  p.throw_parameters.elevation = DegreesToRadians(14.0);
  p.throw_parameters.layover = DegreesToRadians(88.0);
  p.throw_parameters.pitch = 0.0;
  p.throw_parameters.spin_phase = 0.0;
  ExpectJacobianMatchesCentralDifferences(p, ReturnKind::kClosestApproach);
}

// Three free parameters: the local stage's Jet<double, 4> path (five take Jet<double, 8>).
TEST(ThrowObjective, AutodiffJacobianWithFewFreeParametersMatchesCentralDifferences) {
  Problem p = JacobianProblem();
  p.optimization.bounds[static_cast<int>(ThrowParameter::kAzimuth)].reset();
  p.optimization.bounds[static_cast<int>(ThrowParameter::kSpinRate)].reset();
  p.throw_parameters.speed = 14.0;
  p.throw_parameters.elevation = DegreesToRadians(14.0);
  p.throw_parameters.layover = DegreesToRadians(88.0);
  p.throw_parameters.pitch = 0.0;
  p.throw_parameters.spin_phase = 0.0;
  ASSERT_EQ(ThrowObjective(p, p.simulation).num_free(), 3);
  ExpectJacobianMatchesCentralDifferences(p, ReturnKind::kClosestApproach);
}

TEST(ThrowObjective, AutodiffJacobianMatchesCentralDifferencesAtALanding) {
  ExpectJacobianMatchesCentralDifferences(JacobianProblem(), ReturnKind::kLandedFirst);
}

// A throw that lands while still moving outward: the outbound range is the landing point's, so
// its derivative includes the moving landing time (min_range active: the range hinge is on).
TEST(ThrowObjective, AutodiffJacobianMatchesCentralDifferencesWhenTheRangeEndsAtTheLanding) {
  Problem p = JacobianProblem();
  p.environment.air_density = 0.0;  // a stone: it lands while moving away
  p.optimization.min_range = 100.0;
  p.optimization.max_height.reset();
  p.optimization.max_height = 1.0;  // below the release height: active, as the helper requires
  ExpectJacobianMatchesCentralDifferences(p, ReturnKind::kLandedFirst);
}

}  // namespace
}  // namespace boomerang
