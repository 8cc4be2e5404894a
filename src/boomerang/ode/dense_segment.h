// The continuous solution over one accepted step, in Hairer's form
//   y(t0 + s h) = r1 + s (r2 + (1 - s) (r3 + s (r4 + (1 - s) r5))),  s in [0, 1].
// With r5 = 0 this is the cubic Hermite interpolant through (y0, f0) and (y1, f1), which keeps
// RK4's fourth order; Dormand-Prince's r5 raises it to its fourth-order continuous extension.
// Events are located on it, so their times do not depend on where steps happen to end.
#ifndef BOOMERANG_ODE_DENSE_SEGMENT_H_
#define BOOMERANG_ODE_DENSE_SEGMENT_H_

#include <Eigen/Core>

namespace boomerang {

template <typename T, int N>
struct DenseSegment {
  using Vector = Eigen::Matrix<T, N, 1>;

  double t0 = 0.0;
  double h = 0.0;
  Vector r1, r2, r3, r4, r5;

  double t1() const { return t0 + h; }

  // Sets the Hermite part from the end values and the end slopes f0 = y'(t0), f1 = y'(t1).
  void SetHermite(double start, double step, const Vector& y0, const Vector& y1, const Vector& f0,
                  const Vector& f1) {
    t0 = start;
    h = step;
    r1 = y0;
    r2 = y1 - y0;
    r3 = T(step) * f0 - r2;
    r4 = r2 - T(step) * f1 - r3;
    r5.setZero();
  }

  Vector At(double t) const {
    const T s((t - t0) / h);
    const T one_minus_s = T(1) - s;
    return r1 + s * (r2 + one_minus_s * (r3 + s * (r4 + one_minus_s * r5)));
  }

  // dy/dt at t.
  Vector SlopeAt(double t) const {
    const double s = (t - t0) / h;
    // Differentiates the nested form level by level (product rule), which stays as cheap and as
    // well conditioned as the evaluation itself.
    const double u = 1.0 - s;
    // p(s) = r3 + s (r4 + u r5),  p'(s) = r4 + (u - s) r5
    const Vector p = r3 + T(s) * (r4 + T(u) * r5);
    const Vector dp = r4 + T(u - s) * r5;
    // q(s) = r2 + u p,  q' = -p + u p'
    const Vector q = r2 + T(u) * p;
    const Vector dq = -p + T(u) * dp;
    // y = r1 + s q,  y' = q + s q'
    return (q + T(s) * dq) / T(h);
  }
};

}  // namespace boomerang

#endif  // BOOMERANG_ODE_DENSE_SEGMENT_H_
