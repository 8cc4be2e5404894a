// Classical fourth-order Runge-Kutta with a fixed step, templated on the scalar and the system,
// as a DenseOutputStepper (dense_output_stepper.h) whose every step is kept. A system is any
// callable sys(x, &dxdt) for Eigen vectors of size N (time-invariant here).
#ifndef BOOMERANG_ODE_RUNGE_KUTTA4_H_
#define BOOMERANG_ODE_RUNGE_KUTTA4_H_

#include <Eigen/Core>

#include "boomerang/ode/dense_output_stepper.h"
#include "boomerang/ode/dense_segment.h"

namespace boomerang {

template <typename T, int N>
class RungeKutta4 {
 public:
  using Scalar = T;
  using Vector = Eigen::Matrix<T, N, 1>;
  static constexpr int kOrder = 4;

  // step_s: the fixed step [s] that every TryStep proposes next.
  explicit RungeKutta4(double step_s) : step_s_(step_s) {}

  // Advances x by h (step_s, or less where the caller must end a step early). Each step costs
  // four evaluations (the fifth, *f_new, is the next step's first), and the caller holds both end
  // slopes for the Hermite dense output.
  template <typename System>
  StepTrial TryStep(const System& sys, double h, const Vector& x, const Vector& f, Vector* x_new,
                    Vector* f_new) const {
    const T th(h), half(0.5 * h);
    Vector k2, k3, k4;
    sys(Vector(x + half * f), &k2);
    sys(Vector(x + half * k2), &k3);
    sys(Vector(x + th * k3), &k4);
    *x_new = x + (th / T(6)) * (f + T(2) * k2 + T(2) * k3 + k4);
    sys(*x_new, f_new);
    return {true, 0.0, step_s_};
  }

  // The cubic Hermite interpolant through the step's ends, which keeps RK4's fourth order.
  void DenseOutput(double t0, double h, const Vector& x0, const Vector& x1, const Vector& f0,
                   const Vector& f1, DenseSegment<T, N>* segment) const {
    segment->SetHermite(t0, h, x0, x1, f0, f1);
  }

 private:
  double step_s_;
};

static_assert(DenseOutputStepper<RungeKutta4<double, 3>>);

}  // namespace boomerang

#endif  // BOOMERANG_ODE_RUNGE_KUTTA4_H_
