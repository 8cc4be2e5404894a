// Dormand-Prince 5(4) (Hairer, Norsett & Wanner, Solving ODEs I, §II.5): fifth-order solution,
// embedded fourth-order error estimate, first-same-as-last, and Shampine's fourth-order dense
// output. Templated on the scalar; the error norm and hence every accept/reject decision uses
// the scalar part only, so a ceres::Jet run takes exactly the steps of the double run.
#ifndef BOOMERANG_DORMAND_PRINCE5_H_
#define BOOMERANG_DORMAND_PRINCE5_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "boomerang/dense_segment.h"
#include "boomerang/scalar.h"

namespace boomerang {

template <typename T, int N>
class DormandPrince5 {
 public:
  using Vector = Eigen::Matrix<T, N, 1>;

  // One trial step of size h from (t, x) with k1 = sys(x). On return *x_new and *k7 = sys(x_new)
  // hold the proposed solution, *segment its dense output, and the return value is the RMS of
  // the local error scaled by (tolerance + tolerance * |x|): the step is acceptable when <= 1.
  template <typename System>
  double TryStep(const System& sys, double t, double h, double tolerance, const Vector& x,
                 const Vector& k1, Vector* x_new, Vector* k7, DenseSegment<T, N>* segment) const {
    const T th(h);
    Vector k2, k3, k4, k5, k6;
    sys(Vector(x + th * T(1.0 / 5.0) * k1), &k2);
    sys(Vector(x + th * (T(3.0 / 40.0) * k1 + T(9.0 / 40.0) * k2)), &k3);
    sys(Vector(x + th * (T(44.0 / 45.0) * k1 - T(56.0 / 15.0) * k2 + T(32.0 / 9.0) * k3)), &k4);
    sys(Vector(x + th * (T(19372.0 / 6561.0) * k1 - T(25360.0 / 2187.0) * k2 +
                         T(64448.0 / 6561.0) * k3 - T(212.0 / 729.0) * k4)),
        &k5);
    sys(Vector(x + th * (T(9017.0 / 3168.0) * k1 - T(355.0 / 33.0) * k2 + T(46732.0 / 5247.0) * k3 +
                         T(49.0 / 176.0) * k4 - T(5103.0 / 18656.0) * k5)),
        &k6);
    *x_new = x + th * (T(35.0 / 384.0) * k1 + T(500.0 / 1113.0) * k3 + T(125.0 / 192.0) * k4 -
                       T(2187.0 / 6784.0) * k5 + T(11.0 / 84.0) * k6);
    sys(*x_new, k7);

    // Fifth minus fourth order: the local error estimate.
    const Vector error =
        th * (T(71.0 / 57600.0) * k1 - T(71.0 / 16695.0) * k3 + T(71.0 / 1920.0) * k4 -
              T(17253.0 / 339200.0) * k5 + T(22.0 / 525.0) * k6 - T(1.0 / 40.0) * *k7);
    double sum = 0.0;
    for (int i = 0; i < N; ++i) {
      const double scale = tolerance + tolerance * std::max(std::abs(ScalarPart(x(i))),
                                                            std::abs(ScalarPart((*x_new)(i))));
      const double e = ScalarPart(error(i)) / scale;
      sum += e * e;
    }

    segment->SetHermite(t, h, x, *x_new, k1, *k7);
    segment->r5 =
        th * (T(-12715105075.0 / 11282082432.0) * k1 + T(87487479700.0 / 32700410799.0) * k3 -
              T(10690763975.0 / 1880347072.0) * k4 + T(701980252875.0 / 199316789632.0) * k5 -
              T(1453857185.0 / 822651844.0) * k6 + T(69997945.0 / 29380423.0) * *k7);
    return std::sqrt(sum / N);
  }

  // The next step size after a trial with the given error norm: the asymptotic optimum
  // h (1/err)^(1/5) with safety factor 0.9, limited to a factor in [0.2, 5] per step (and
  // to no growth right after a rejection, as in Hairer's DOPRI5).
  static double NextStepSize(double h, double error_norm, bool after_rejection) {
    const double max_growth = after_rejection ? 1.0 : 5.0;
    if (error_norm <= 0.0) return h * max_growth;
    const double factor = 0.9 * std::pow(error_norm, -0.2);
    return h * std::clamp(factor, 0.2, max_growth);
  }
};

}  // namespace boomerang

#endif  // BOOMERANG_DORMAND_PRINCE5_H_
