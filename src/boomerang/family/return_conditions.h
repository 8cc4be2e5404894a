// The return conditions of a throw as a curve function (curve_continuation.h) of its free
// parameters in box units (each scaled to [0, 1] over its bounds): F = B^T (P(t*) - C), the miss
// in an orthonormal basis B of the plane normal to the return velocity V(t*). At a closest
// approach (P - C) . V = 0, so |F| is the miss itself, and on the family the miss Jacobian J has
// V^T J = 0: the 2 x n Jacobian B^T J keeps its full rank where the 3 x n one is singular. B is
// e1 = (Z x V) / |Z x V| (horizontal, across the flight path) and e2 = V x e1 / |V|: continuous
// in V, so the sign of det [F'; t] changes only where F' loses rank. Internal to the tracer.
//
// Margins, each >= 0 where a throw is admissible: for each free parameter u_i and 1 - u_i (its
// bounds); for each constraint of [optimize], slack minus its residual (throw_objective.h: in
// metres, as DescribeConstraintViolations judges it); +1 for a closest approach, -1 for a
// landing or a run that ends first.
#ifndef BOOMERANG_FAMILY_RETURN_CONDITIONS_H_
#define BOOMERANG_FAMILY_RETURN_CONDITIONS_H_

#include <Eigen/Core>
#include <vector>

#include "boomerang/core/curve_continuation.h"
#include "boomerang/core/stop_condition.h"
#include "boomerang/model/problem.h"
#include "boomerang/objective/throw_constraints.h"
#include "boomerang/objective/throw_objective.h"

namespace boomerang::internal {

// The orthonormal basis (e1, e2) of the plane normal to v described above, as columns.
Eigen::Matrix<double, 3, 2> MissPlaneBasis(const Eigen::Vector3d& v);

class ReturnConditions final : public CurveFunction {
 public:
  enum class MarginKind { kLowerBound, kUpperBound, kConstraint, kReturnKind };
  struct Margin {
    MarginKind kind = MarginKind::kReturnKind;
    int free_index = 0;                           // the bounds': which free parameter
    const ThrowConstraint* constraint = nullptr;  // kConstraint: its row
  };

  // `problem` frees the traced parameters only (the held ones in its [throw]); its flights use
  // problem.simulation and stop with `stop`. `slack` [m] as in DescribeConstraintViolations.
  ReturnConditions(const Problem& problem, double slack, const StopCondition& stop);

  int dimension() const override { return objective_.num_free(); }
  int num_margins() const override { return static_cast<int>(margins_.size()); }
  CurveEvaluation Evaluate(const Eigen::VectorXd& u, bool with_jacobian) const override;

  const Margin& margin(int j) const { return margins_[j]; }
  const ThrowObjective& objective() const { return objective_; }
  // Box units and the free parameters' values (SI units, radians), both ways.
  std::vector<double> FreeValues(const Eigen::VectorXd& u) const;
  Eigen::VectorXd BoxCoordinates(const std::vector<double>& free_values) const;
  // The width of free parameter i's bounds: d value / d u_i.
  double Width(int i) const { return objective_.upper_bounds()[i] - objective_.lower_bounds()[i]; }

 private:
  // F and the margins at u from its flight's miss, return velocity and figures.
  void Fill(const Eigen::VectorXd& u, const FlightResult& flight, const Eigen::Vector3d& miss,
            CurveEvaluation* e) const;

  ThrowObjective objective_;
  double slack_ = 0.0;
  std::vector<Margin> margins_;
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_FAMILY_RETURN_CONDITIONS_H_
