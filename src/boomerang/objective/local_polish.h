// The optimizer's second stage: Levenberg-Marquardt (Ceres) on the residuals of ThrowObjective,
// with Jacobians by automatic differentiation through the templated simulator: the throw's
// objective as a BoundedResidual (bounded_residual.h) handed to the polish of any residual with
// bounds (bounded_residual_polish.h). local_polish.cc is the only translation unit that
// instantiates the simulator on ceres::Jet.
#ifndef BOOMERANG_OBJECTIVE_LOCAL_POLISH_H_
#define BOOMERANG_OBJECTIVE_LOCAL_POLISH_H_

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "boomerang/core/stop_condition.h"
#include "boomerang/objective/bounded_residual.h"
#include "boomerang/objective/throw_objective.h"

namespace boomerang::internal {

// Polishes `start` within the objective's bounds, until `stop` says so (checked after every
// Levenberg-Marquardt iteration; a Jacobian flight in progress is cut by the objective's own stop
// condition, so the step it belonged to is rejected). Ceres' own clock is not used, so that a
// simulated clock governs the polish too. `on_iteration(miss)` is called after each iteration and
// returns false to stop; a stopped polish keeps the best point it reached. It ends successfully
// as soon as the cost is at most stop_cost (0: only Ceres' own rules end it;
// OptimizerOptions::StopCost() for the optimizer). An iteration that lowers the cost by less than
// function_tolerance of it ends the polish too (unset: PolishFunctionTolerance of the objective's
// robust samples). A robust objective's samples are evaluated on up to num_threads threads (the
// result does not depend on it).
LocalPolishResult RunLocalPolish(const ThrowObjective& objective, const std::vector<double>& start,
                                 int max_iterations, const StopCondition& stop,
                                 const std::function<bool(double)>& on_iteration,
                                 int num_threads = 1, double stop_cost = 0.0,
                                 std::optional<double> function_tolerance = std::nullopt);

// The relative decrease in an iteration below which a polish ends. A nominal polish (no robust
// samples) converging on a return falls by large factors, so a part in 10^4 means it has stalled
// where no throw returns (a minimum held by a bound or a constraint's hinge). A robust objective
// over K samples is itself an estimate, with a relative sampling error of about 1/sqrt(K) (a
// squared miss scatters by about its own mean: 25 % at K = 16); its optimum is the samples', and
// an iteration gaining less than a hundredth of that error refines it beyond anything the
// samples can tell about the scatter: max(1e-4, 0.01 / sqrt(K)).
double PolishFunctionTolerance(int robust_samples);

// The residuals and their Jacobian (row-major, num_residuals x num_free) at `free_values`, by
// automatic differentiation: the quantity the local stage uses, exposed for tests and for the
// family tracer: its return conditions (return_conditions.h), which also take the flight's
// summary from the same run (`flight`, may be null; in robust mode robust sample 0's, as in
// ThrowObjective::Residuals), and a member's sensitivities where a flight of their central
// differences fails (miss_sensitivities.h).
void EvaluateResidualJacobian(const ThrowObjective& objective,
                              const std::vector<double>& free_values,
                              std::vector<double>* residuals, std::vector<double>* jacobian,
                              FlightResult* flight = nullptr);

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_LOCAL_POLISH_H_
