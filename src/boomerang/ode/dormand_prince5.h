// Dormand-Prince 5(4) (Hairer, Norsett & Wanner, Solving ODEs I, §II.5): fifth-order solution,
// embedded fourth-order error estimate, first-same-as-last, and Shampine's fourth-order dense
// output. Templated on the scalar; the error norm and hence every accept/reject decision uses
// the scalar part only, so a ceres::Jet run takes exactly the steps of the double run.
#ifndef BOOMERANG_ODE_DORMAND_PRINCE5_H_
#define BOOMERANG_ODE_DORMAND_PRINCE5_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "boomerang/core/scalar.h"
#include "boomerang/ode/dense_segment.h"

namespace boomerang {

template <typename T, int N>
class DormandPrince5 {
 public:
  using Vector = Eigen::Matrix<T, N, 1>;

  // One trial step of size h from x with k1 = sys(x). On return *x_new and *k7 = sys(x_new)
  // hold the proposed solution, and the return value is the RMS of the local error scaled by
  // (tolerance + tolerance * |x|): the step is acceptable when <= 1. The stages are kept, so that
  // DenseOutput can describe the step afterwards; it is only asked for the steps that hold an
  // event or an output sample, which saves a fifth of the work of a flight that records none.
  template <typename System>
  double TryStep(const System& sys, double h, double tolerance, const Vector& x, const Vector& k1,
                 Vector* x_new, Vector* k7) {
    // h and the tableau are doubles, not T: for a Jet, a product with a double is half a Jet
    // product (a fifth of the derivative flight was these sums); for double nothing changes.
    Vector k2;
    k1_ = k1;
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

    // Fifth minus fourth order: the local error estimate.
    const Vector error =
        h * ((71.0 / 57600.0) * k1 - (71.0 / 16695.0) * k3_ + (71.0 / 1920.0) * k4_ -
             (17253.0 / 339200.0) * k5_ + (22.0 / 525.0) * k6_ - (1.0 / 40.0) * *k7);
    double sum;
    if constexpr (std::is_same_v<T, double>) {
      // Vectorised: the per-component divisions are a tenth of a step's work otherwise.
      const auto scale = tolerance * (1.0 + x.array().abs().max(x_new->array().abs()));
      sum = (error.array() / scale).square().sum();
    } else {
      sum = 0.0;
      for (int i = 0; i < N; ++i) {
        const double scale = tolerance * (1.0 + std::max(std::abs(ScalarPart(x(i))),
                                                         std::abs(ScalarPart((*x_new)(i)))));
        const double e = ScalarPart(error(i)) / scale;
        sum += e * e;
      }
    }
    return std::sqrt(sum / N);
  }

  // The continuous extension of the last TryStep, from t0 over h, between x0 and x1 = *x_new
  // with k7 = sys(x1).
  void DenseOutput(double t0, double h, const Vector& x0, const Vector& x1, const Vector& k7,
                   DenseSegment<T, N>* segment) const {
    segment->SetHermite(t0, h, x0, x1, k1_, k7);
    segment->r5 =
        h * ((-12715105075.0 / 11282082432.0) * k1_ + (87487479700.0 / 32700410799.0) * k3_ -
             (10690763975.0 / 1880347072.0) * k4_ + (701980252875.0 / 199316789632.0) * k5_ -
             (1453857185.0 / 822651844.0) * k6_ + (69997945.0 / 29380423.0) * k7);
  }

 private:
  Vector k1_, k3_, k4_, k5_, k6_;
};

// Step-size control for DOPRI5: the asymptotic optimum h err^(-1/5) with safety factor 0.9, a
// step may shrink to a fifth and grow fivefold, and does not grow right after a rejection (as in
// Hairer's DOPRI5). Hairer's proportional-integral variant (beta = 0.04) was measured on the
// paper's flight and took 2.5 % more evaluations: the spin keeps the error smooth, so the
// integral term only adds caution.
class StepSizeController {
 public:
  // The next step size after a trial of size h with the given error norm.
  double Next(double h, double error_norm, bool accepted) {
    if (!std::isfinite(error_norm)) {
      after_rejection_ = true;
      return 0.2 * h;
    }
    const double max_growth = (accepted && !after_rejection_) ? 5.0 : 1.0;
    after_rejection_ = !accepted;
    if (error_norm <= 0.0) return h * max_growth;
    return h * std::clamp(0.9 * std::pow(error_norm, -0.2), 0.2, max_growth);
  }

 private:
  bool after_rejection_ = false;
};

}  // namespace boomerang

#endif  // BOOMERANG_ODE_DORMAND_PRINCE5_H_
