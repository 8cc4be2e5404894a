// The interface the flight loop steps with, after Boost.Odeint's dense-output steppers: a stepper
// tries one step from (x, f = x'), says whether to keep it and what size to try next, and on
// request describes a kept step's continuous solution (a DenseSegment) for event location and
// output samples. RungeKutta4 (fixed step) and DormandPrince5 (adaptive) both model it, so the
// loop (flight/flight_integrator.h) holds no choice between methods.
#ifndef BOOMERANG_ODE_DENSE_OUTPUT_STEPPER_H_
#define BOOMERANG_ODE_DENSE_OUTPUT_STEPPER_H_

#include <Eigen/Core>
#include <concepts>

#include "boomerang/ode/dense_segment.h"

namespace boomerang {

// What one trial step tells the loop; ignoring it would ignore a rejection.
struct [[nodiscard]] StepTrial {
  bool accepted = true;     // The step may be kept (false for a NaN error too).
  double error_norm = 0.0;  // The scaled local error estimate; 0 for a fixed-step method.
  double next_step = 0.0;   // The step size to try next [s].
};

namespace internal {
// A stand-in system for the concept's check: any callable sys(x, &dxdt) will do.
template <typename Vector>
struct SystemArchetype {
  void operator()(const Vector& x, Vector* dxdt) const;
};
}  // namespace internal

// S::Vector is the state type; S::kOrder the order of the kept solution.
//   TryStep(sys, h, x, f, &x_new, &f_new): f = sys(x) on entry; *x_new is the proposed state
//     after h and *f_new = sys(*x_new), whether or not the step is accepted.
//   DenseOutput(t0, h, x0, x1, f0, f1, &segment): the last TryStep's continuous solution over
//     [t0, t0 + h], given its end points and end slopes: x0 and f0 exactly as given to that
//     TryStep, x1 and f1 as it returned them (dopri5 combines them with the stages it kept);
//     valid only right after that TryStep.
template <typename S>
concept DenseOutputStepper =
    requires(S stepper, const S& kept, const internal::SystemArchetype<typename S::Vector>& sys,
             double h, const typename S::Vector& x, typename S::Vector* out,
             DenseSegment<typename S::Scalar, S::Vector::RowsAtCompileTime>* segment) {
  { stepper.TryStep(sys, h, x, x, out, out) } -> std::same_as<StepTrial>;
  kept.DenseOutput(h, h, x, x, x, x, segment);
  { S::kOrder } -> std::convertible_to<int>;
};

}  // namespace boomerang

#endif  // BOOMERANG_ODE_DENSE_OUTPUT_STEPPER_H_
