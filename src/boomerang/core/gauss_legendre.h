// Gauss-Legendre quadrature on [-1, 1]: n points integrate polynomials of degree 2n - 1 exactly.
#ifndef BOOMERANG_CORE_GAUSS_LEGENDRE_H_
#define BOOMERANG_CORE_GAUSS_LEGENDRE_H_

#include <vector>

namespace boomerang {

struct QuadratureRule {
  std::vector<double> nodes;    // in (-1, 1), increasing
  std::vector<double> weights;  // positive, summing to 2
};

// Precondition: 1 <= n <= 256 (throws std::invalid_argument otherwise). Nodes by Newton's method
// on P_n from Tricomi's initial guesses, to machine precision.
QuadratureRule GaussLegendreRule(int n);

}  // namespace boomerang

#endif  // BOOMERANG_CORE_GAUSS_LEGENDRE_H_
