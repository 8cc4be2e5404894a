// Classical fourth-order Runge-Kutta with a fixed step, templated on the scalar and the system.
// A system is any callable sys(x, &dxdt) for Eigen vectors of size N (time-invariant here).
#ifndef BOOMERANG_ODE_RUNGE_KUTTA4_H_
#define BOOMERANG_ODE_RUNGE_KUTTA4_H_

#include <Eigen/Core>

#include "boomerang/ode/dense_segment.h"

namespace boomerang {

template <typename T, int N>
class RungeKutta4 {
 public:
  using Vector = Eigen::Matrix<T, N, 1>;

  // Advances x by h. f = sys(x) on entry and sys(x_new) on exit, so each step costs four
  // evaluations (the fifth is the next step's first) and the caller holds both end slopes for
  // the Hermite dense output (DenseSegment::SetHermite).
  template <typename System>
  void Step(const System& sys, double h, Vector* x, Vector* f) const {
    const T th(h), half(0.5 * h);
    Vector k2, k3, k4;
    sys(Vector(*x + half * *f), &k2);
    sys(Vector(*x + half * k2), &k3);
    sys(Vector(*x + th * k3), &k4);
    *x += (th / T(6)) * (*f + T(2) * k2 + T(2) * k3 + k4);
    sys(*x, f);
  }
};

}  // namespace boomerang

#endif  // BOOMERANG_ODE_RUNGE_KUTTA4_H_
