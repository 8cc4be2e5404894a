// The optimizer's autodiff Jacobian (Ceres Jets through the integrator and the located return
// time) against central differences of the double evaluation, shared by the nominal and the
// robust objectives' tests.
//
// The bound: at simulation tolerance 1e-12 the flights' global error is below about 1e-10 m, so
// central differences with step h carry noise below 2e-10 / h plus truncation h^2 |f'''| / 6;
// with h = 1e-4 (m/s, rad) both stay below 1e-5 for derivatives of order 10-100 m per unit,
// hence 1e-5 (1 + |J|) per entry. The objective's problem must fly at tolerance 1e-12.
#ifndef BOOMERANG_TESTS_JACOBIAN_CHECK_H_
#define BOOMERANG_TESTS_JACOBIAN_CHECK_H_

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/throw_objective.h"

namespace boomerang::testing {

// Checks the Jacobian at free values x and returns it (row-major, num_residuals x num_free);
// `residuals` (may be null) receives the Jet run's residuals. With `kind`, every perturbed flight
// must return in the same way (a change of kind is a jump, not a derivative).
inline std::vector<double> CheckedJacobian(const ThrowObjective& objective,
                                           const std::vector<double>& x,
                                           std::optional<ReturnKind> kind = std::nullopt,
                                           std::vector<double>* residuals = nullptr) {
  std::vector<double> jet_residuals, jacobian;
  internal::EvaluateResidualJacobian(objective, x, &jet_residuals, &jacobian);
  if (residuals != nullptr) *residuals = jet_residuals;
  const int m = objective.num_residuals(), n = objective.num_free();
  const double h = 1e-4;
  for (int k = 0; k < n; ++k) {
    std::vector<double> plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const ObjectiveEvaluation ep = objective.Evaluate(plus.data());
    const ObjectiveEvaluation em = objective.Evaluate(minus.data());
    if (kind) {
      EXPECT_EQ(ep.return_kind, *kind);
      EXPECT_EQ(em.return_kind, *kind);
    }
    for (int i = 0; i < m; ++i) {
      const double numeric = (ep.residuals[i] - em.residuals[i]) / (2 * h);
      const double exact = jacobian[i * n + k];
      EXPECT_NEAR(exact, numeric, 1e-5 * (1.0 + std::abs(numeric)))
          << "residual " << i << " parameter " << ThrowParameterKey(objective.free_parameters()[k]);
    }
  }
  return jacobian;
}

}  // namespace boomerang::testing

#endif  // BOOMERANG_TESTS_JACOBIAN_CHECK_H_
