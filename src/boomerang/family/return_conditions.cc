#include "boomerang/family/return_conditions.h"

#include <cmath>

#include "boomerang/objective/local_polish.h"

namespace boomerang::internal {

Eigen::Matrix<double, 3, 2> MissPlaneBasis(const Eigen::Vector3d& v) {
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(v);
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = across.normalized();
  basis.col(1) = v.cross(basis.col(0)).normalized();
  return basis;
}

ReturnConditions::ReturnConditions(const Problem& problem, double slack, const StopCondition& stop)
    : objective_(problem, problem.simulation), slack_(slack) {
  objective_.set_stop_condition(stop);
  for (int i = 0; i < objective_.num_free(); ++i) {
    margins_.push_back({MarginKind::kLowerBound, i, {}});
    margins_.push_back({MarginKind::kUpperBound, i, {}});
  }
  for (const ThrowConstraint& c : kThrowConstraints) {
    if (c.limit(problem.optimization)) margins_.push_back({MarginKind::kConstraint, 0, &c});
  }
  margins_.push_back({MarginKind::kReturnKind, 0, {}});
}

std::vector<double> ReturnConditions::FreeValues(const Eigen::VectorXd& u) const {
  std::vector<double> values(objective_.num_free());
  for (int i = 0; i < objective_.num_free(); ++i) {
    values[i] = objective_.lower_bounds()[i] + u(i) * Width(i);
  }
  return values;
}

Eigen::VectorXd ReturnConditions::BoxCoordinates(const std::vector<double>& free_values) const {
  Eigen::VectorXd u(objective_.num_free());
  for (int i = 0; i < objective_.num_free(); ++i) {
    u(i) = (free_values[i] - objective_.lower_bounds()[i]) / Width(i);
  }
  return u;
}

CurveEvaluation ReturnConditions::Evaluate(const Eigen::VectorXd& u, bool with_jacobian) const {
  CurveEvaluation e;
  const std::vector<double> free = FreeValues(u);
  const int n = objective_.num_free();
  std::vector<double> residuals(objective_.num_residuals());
  std::vector<double> jacobian;
  FlightResult flight;
  if (with_jacobian) {
    EvaluateResidualJacobian(objective_, free, &residuals, &jacobian, &flight);
  } else {
    objective_.Residuals<double>(objective_.FullThrow(free.data()), residuals.data(), &flight);
  }
  if (!flight.IsPhysical()) return e;
  const Eigen::Vector3d& v = flight.return_point.velocity;
  // The basis needs a velocity that is not vertical (a return that falls straight down).
  if (!(Eigen::Vector3d::UnitZ().cross(v).norm() > 1e-9 * (1.0 + v.norm()))) return e;
  Fill(u, flight, Eigen::Vector3d(residuals[0], residuals[1], residuals[2]), &e);
  if (with_jacobian) {
    // Row-major, num_residuals x n: the miss rows first; d/du_i = width_i d/dp_i.
    Eigen::Matrix<double, 3, Eigen::Dynamic> miss_jacobian(3, n);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < n; ++c) miss_jacobian(r, c) = jacobian[r * n + c] * Width(c);
    }
    e.jacobian = MissPlaneBasis(v).transpose() * miss_jacobian;
  }
  return e;
}

void ReturnConditions::Fill(const Eigen::VectorXd& u, const FlightResult& flight,
                            const Eigen::Vector3d& miss, CurveEvaluation* e) const {
  e->ok = true;
  e->f = MissPlaneBasis(flight.return_point.velocity).transpose() * miss;
  const OptimizationSpec& spec = objective_.problem().optimization;
  const ThrowFigures<double> figures = ThrowFiguresOf(flight);
  e->margins.resize(num_margins());
  for (int j = 0; j < num_margins(); ++j) {
    const Margin& m = margins_[j];
    double value = 0.0;
    switch (m.kind) {
      case MarginKind::kLowerBound:
        value = u(m.free_index);
        break;
      case MarginKind::kUpperBound:
        value = 1.0 - u(m.free_index);
        break;
      case MarginKind::kConstraint:
        value = slack_ - m.constraint->Violation(figures[static_cast<int>(m.constraint->figure)],
                                                 *m.constraint->limit(spec)) *
                             m.constraint->residual_scale;
        break;
      case MarginKind::kReturnKind:
        value = flight.return_point.kind == ReturnKind::kClosestApproach ? 1.0 : -1.0;
        break;
    }
    e->margins(j) = value;
  }
}

}  // namespace boomerang::internal
