// Dormand-Prince 5(4) (Hairer, Norsett & Wanner, Solving ODEs I, §II.5): fifth-order solution,
// embedded fourth-order error estimate, first-same-as-last, and Shampine's fourth-order dense
// output, as a DenseOutputStepper (dense_output_stepper.h) with its own step-size control.
// Templated on the scalar; the error norm and hence every accept/reject decision uses the scalar
// part only, so a ceres::Jet run takes exactly the steps of the double run.
#ifndef BOOMERANG_ODE_DORMAND_PRINCE5_H_
#define BOOMERANG_ODE_DORMAND_PRINCE5_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "boomerang/core/scalar.h"
#include "boomerang/ode/dense_output_stepper.h"
#include "boomerang/ode/dense_segment.h"
#include "boomerang/ode/step_size_controller.h"

namespace boomerang {

template <typename T, int N>
class DormandPrince5 {
 public:
  using Scalar = T;
  using Vector = Eigen::Matrix<T, N, 1>;
  static constexpr int kOrder = 5;

  // integrator_tolerance: the relative and absolute tolerance of each step's local error;
  // error_scales: each component's absolute scale (StateBlock::error_scale), 1 by default.
  explicit DormandPrince5(
      double integrator_tolerance,
      const Eigen::Matrix<double, N, 1>& error_scales = Eigen::Matrix<double, N, 1>::Ones())
      : integrator_tolerance_(integrator_tolerance), error_scales_(error_scales) {}

  // One trial step of size h from x with k1 = sys(x). On return *x_new and *k7 = sys(x_new)
  // hold the proposed solution; the error norm is the RMS of the local error scaled by
  // tolerance * (error_scale + |x|), and the step is accepted when it is <= 1. The stages are
  // kept, so that DenseOutput can describe the step afterwards; it is only asked for the steps
  // that hold an event or an output sample, which saves a fifth of the work of a flight that
  // records none.
  template <typename System>
  StepTrial TryStep(const System& sys, double h, const Vector& x, const Vector& k1, Vector* x_new,
                    Vector* k7) {
    const double error_norm = ErrorNorm(sys, h, x, k1, x_new, k7);
    const bool accepted = error_norm <= 1.0;  // false for NaN too
    return {accepted, error_norm, controller_.Next(h, error_norm, accepted)};
  }

  // The continuous extension of the last TryStep, from t0 over h, between x0 and x1 = *x_new
  // with k1 = sys(x0) and k7 = sys(x1) as given to and returned by it.
  void DenseOutput(double t0, double h, const Vector& x0, const Vector& x1, const Vector& k1,
                   const Vector& k7, DenseSegment<T, N>* segment) const {
    segment->SetHermite(t0, h, x0, x1, k1, k7);
    segment->r5 =
        h * ((-12715105075.0 / 11282082432.0) * k1 + (87487479700.0 / 32700410799.0) * k3_ -
             (10690763975.0 / 1880347072.0) * k4_ + (701980252875.0 / 199316789632.0) * k5_ -
             (1453857185.0 / 822651844.0) * k6_ + (69997945.0 / 29380423.0) * k7);
  }

 private:
  template <typename System>
  double ErrorNorm(const System& sys, double h, const Vector& x, const Vector& k1, Vector* x_new,
                   Vector* k7) {
    // h and the tableau are doubles, not T: for a Jet, a product with a double is half a Jet
    // product (a fifth of the derivative flight was these sums); for double nothing changes.
    Vector k2;
    sys(Vector(x + h * (1.0 / 5.0) * k1), &k2);
    sys(Vector(x + h * ((3.0 / 40.0) * k1 + (9.0 / 40.0) * k2)), &k3_);
    sys(Vector(x + h * ((44.0 / 45.0) * k1 - (56.0 / 15.0) * k2 + (32.0 / 9.0) * k3_)), &k4_);
    sys(Vector(x + h * ((19372.0 / 6561.0) * k1 - (25360.0 / 2187.0) * k2 +
                        (64448.0 / 6561.0) * k3_ - (212.0 / 729.0) * k4_)),
        &k5_);
    sys(Vector(x + h * ((9017.0 / 3168.0) * k1 - (355.0 / 33.0) * k2 + (46732.0 / 5247.0) * k3_ +
                        (49.0 / 176.0) * k4_ - (5103.0 / 18656.0) * k5_)),
        &k6_);
    *x_new = x + h * ((35.0 / 384.0) * k1 + (500.0 / 1113.0) * k3_ + (125.0 / 192.0) * k4_ -
                      (2187.0 / 6784.0) * k5_ + (11.0 / 84.0) * k6_);
    sys(*x_new, k7);

    // Fifth minus fourth order: the local error estimate, scaled component by component.
    const double tolerance = integrator_tolerance_;
    double sum = 0.0;
    if constexpr (std::is_same_v<T, double>) {
      const Vector error =
          h * ((71.0 / 57600.0) * k1 - (71.0 / 16695.0) * k3_ + (71.0 / 1920.0) * k4_ -
               (17253.0 / 339200.0) * k5_ + (22.0 / 525.0) * k6_ - (1.0 / 40.0) * *k7);
      // Vectorised: the per-component divisions are a tenth of a step's work otherwise.
      // With every error scale 1 this rounds as tolerance * (1 + |x|) did: 1 + a is the same sum.
      const auto scale =
          tolerance * (error_scales_.array() + x.array().abs().max(x_new->array().abs()));
      sum = (error.array() / scale).square().sum();
    } else {
      // Only the values decide the step, so the error is formed from the stages' values alone
      // (the same operations in the same order as the Jet expression's value part, so the same
      // bits): its derivatives would be thrown away.
      for (int i = 0; i < N; ++i) {
        const double e =
            h * ((71.0 / 57600.0) * ScalarPart(k1(i)) - (71.0 / 16695.0) * ScalarPart(k3_(i)) +
                 (71.0 / 1920.0) * ScalarPart(k4_(i)) - (17253.0 / 339200.0) * ScalarPart(k5_(i)) +
                 (22.0 / 525.0) * ScalarPart(k6_(i)) - (1.0 / 40.0) * ScalarPart((*k7)(i)));
        const double scale =
            tolerance * (error_scales_(i) +
                         std::max(std::abs(ScalarPart(x(i))), std::abs(ScalarPart((*x_new)(i)))));
        const double scaled = e / scale;
        sum += scaled * scaled;
      }
    }
    return std::sqrt(sum / N);
  }

  double integrator_tolerance_;
  Eigen::Matrix<double, N, 1> error_scales_;
  StepSizeController controller_;
  Vector k3_, k4_, k5_, k6_;
};

static_assert(DenseOutputStepper<DormandPrince5<double, 3>>);

}  // namespace boomerang

#endif  // BOOMERANG_ODE_DORMAND_PRINCE5_H_
