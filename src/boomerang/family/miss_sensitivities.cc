#include "boomerang/family/miss_sensitivities.h"

#include <cmath>
#include <limits>
#include <optional>

#include "boomerang/core/parallel_for.h"
#include "boomerang/dispersion/dispersion_sampler.h"
#include "boomerang/family/return_conditions.h"
#include "boomerang/flight/return_point_shift.h"
#include "boomerang/model/throw_parameter_units.h"
#include "boomerang/model/throw_state.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/throw_objective.h"

namespace boomerang::internal {
namespace {

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

// dP/dx (3 x n, SI per SI) of the discretised flight by automatic differentiation (ceres::Jet),
// the catch point pinned as MovedThrow pins it; nothing when that flight is not physical (its
// residuals are then the failure penalty, whose derivative is zero, not the flight's).
std::optional<Eigen::MatrixXd> JetMissJacobian(const Problem& problem, const StopCondition& stop) {
  Problem pinned = problem;
  pinned.objective.catch_point = problem.CatchPoint();
  ThrowObjective objective(pinned, pinned.simulation);
  objective.set_stop_condition(stop);
  const std::vector<double> free = objective.FreeValues(ToThrowVector(pinned.throw_parameters));
  std::vector<double> residuals, jacobian;
  FlightResult flight;
  EvaluateResidualJacobian(objective, free, &residuals, &jacobian, &flight);
  if (!flight.IsPhysical()) return std::nullopt;
  const int n = objective.num_free();
  Eigen::MatrixXd j(3, n);
  for (int r = 0; r < 3; ++r) {  // the first three residuals are the miss P(t*) - C
    for (int c = 0; c < n; ++c) j(r, c) = jacobian[r * n + c];
  }
  return j;
}

}  // namespace

Problem MovedThrow(const Problem& problem, ThrowParameter parameter, double delta) {
  ThrowVector<double> error{};
  error[static_cast<int>(parameter)] = delta;
  return WithThrowError(problem, error);
}

// A tenth of a unit keeps both errors of a central difference small. The truncation error,
// h^2 |P'''| / 6, falls with the step: on the blade-element sport V (problems/sport_v_wind.toml)
// halving it from a tenth moves a term of the start member by at most 0.003 m per unit, and the
// spin term by 0.02 m per rev/s at the ends of its curve, where the path bends most. The flights'
// own error is no smooth function of the throw (the steps that the error control chooses change by
// jumps): at the sport V's 1e-8 its return point lies 0.03 mm from the one flown at 1e-11, which
// the difference of two flights divides by 2h: under 0.3 mm per unit at this step, 30 mm at a
// thousandth of a unit. The Jet Jacobian has no such floor, but it is the derivative of the steps
// taken, not of the flight: with the section polars' slopes jumping at every row of their tables,
// it was tens of per cent off in the sport V's spin term (docs/family.md).
double SensitivityStep(ThrowParameter parameter) { return 0.1 * FileUnitOf(parameter).si_per_unit; }

MissSensitivities ComputeMissSensitivities(const Problem& problem,
                                           const Eigen::Vector3d& return_velocity,
                                           const StopCondition& stop, int num_threads) {
  std::vector<ThrowParameter> free;
  for (int i = 0; i < kThrowParameterCount; ++i) {
    if (problem.optimization.bounds[i]) free.push_back(static_cast<ThrowParameter>(i));
  }
  const int n = static_cast<int>(free.size());
  std::vector<ReturnPointShift> shifts(free.size());
  // Nested in the members' loop, which reports refused threads; here one only slows them.
  static_cast<void>(RunParallel(n, num_threads, [&](int c) {
    const double h = SensitivityStep(free[c]);
    shifts[c] = FlyReturnPointShift(MovedThrow(problem, free[c], h),
                                    MovedThrow(problem, free[c], -h), stop);
  }));
  MissSensitivities result;
  result.flights = 2L * n;
  // Onto the plane normal to V(t*), B B^T: at a closest approach the miss is normal to V, so its
  // first-order change lies in that plane too ((P - C) . V = 0 for every throw, and P - C = 0 on
  // the family, so dP/dx . V = 0 there). The along-path part of a difference is what it adds
  // beyond first order (the two throws' closest approaches sit at different places along their
  // curved paths, O(h^2)) and the member's own residual miss times the turn of V: no miss of a
  // catch.
  const Eigen::Matrix<double, 3, 2> b = MissPlaneBasis(return_velocity);
  const Eigen::Matrix3d onto_miss_plane = b * b.transpose();
  std::optional<std::optional<Eigen::MatrixXd>> jet;  // outer: tried; inner: it flew
  double sum = 0.0;
  for (int c = 0; c < n; ++c) {
    Eigen::Vector3d per_si = Eigen::Vector3d::Constant(kUnknown);
    if (shifts[c].stopped) {
      // The time limit or an interrupt, not the throw: the column is not known (and a Jet
      // flight under the same stop would be cut short too).
      result.known = false;
    } else if (shifts[c].IsComparable()) {
      per_si = shifts[c].shift / (2.0 * SensitivityStep(free[c]));
    } else {
      // A flight that the numerics cut short has no return point to take a difference of, and a
      // landing on one side against a closest approach on the other no smooth difference: the
      // derivative of the member's own discretised flight stands in for this column.
      if (!jet) {
        jet = JetMissJacobian(problem, stop);
        result.jacobian_flights = 1;
      }
      if (*jet) {
        per_si = (**jet).col(c);
      } else {
        result.known = false;
      }
    }
    MissSensitivity s;
    s.parameter = free[c];
    s.miss_per_unit = onto_miss_plane * per_si * FileUnitOf(free[c]).si_per_unit;
    s.horizontal_miss_per_unit = s.miss_per_unit.head<2>().norm();
    sum += s.horizontal_miss_per_unit * s.horizontal_miss_per_unit;
    result.sensitivities.push_back(s);
  }
  result.linearized_miss = result.known ? std::sqrt(sum) : kUnknown;
  return result;
}

}  // namespace boomerang::internal
