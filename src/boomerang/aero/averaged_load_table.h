// The averaged model's loads, tabulated once per boomerang so that an evaluation costs a table
// look-up instead of blade elements x phases x 3 (docs/physics.md §10.4).
//
// Two exact properties of the loads averaged over a whole revolution make a 2-D table enough:
// - homogeneity: every element's velocity u = V + omega x r scales with (V, omega), and the angle
//   of attack does not, so L(s V, s omega) = s^2 L(V, omega) for s > 0;
// - symmetry about the spin axis: turning V and (p, q) about z turns the averaged loads with them.
// So with q^2 = |V|^2 + (r R)^2 and the disc frame turned to put V's horizontal part on x, the
// loads are q^2 g(a, b) + q J(a, b) (p', q') to first order in the precession rate, where
// a = atan2(V_h, s r R) in [0, pi] is the advance angle (s the spin sign of the planform: past
// pi/2 the boomerang spins backwards) and b = atan2(V_n, hypot(V_h, r R)) in [-pi/2, pi/2] the
// inflow angle. g and J are tabulated on a uniform (a, b) grid and interpolated by Catmull-Rom
// splines (C^1, third order), which keeps the right-hand side smooth for the integrator and for
// ceres::Jet.
#ifndef BOOMERANG_AERO_AVERAGED_LOAD_TABLE_H_
#define BOOMERANG_AERO_AVERAGED_LOAD_TABLE_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "boomerang/aero/aerodynamic_loads.h"
#include "boomerang/aero/blade_element_aerodynamics.h"
#include "boomerang/core/scalar.h"

namespace boomerang {

// The loads at zero precession rate and their derivatives in the rate (p, q), disc frame.
template <typename T>
struct LinearizedAveragedLoads {
  AerodynamicLoads<T> at_rest;
  Vector3<T> force_p, force_q, torque_p, torque_q;
};

class AveragedLoadTable {
 public:
  // averaged: the blade elements replicated over the spin phases (BladeElementAerodynamics with
  // phases > 1); tip_radius R > 0 [m]; spin_sign +1 (right-handed) or -1. Precondition:
  // advance_nodes, inflow_nodes >= 4.
  AveragedLoadTable(const BladeElementAerodynamics& averaged, double tip_radius, double spin_sign,
                    int advance_nodes = 49, int inflow_nodes = 41);

  template <typename T>
  LinearizedAveragedLoads<T> Lookup(const Vector3<T>& v_air_disc, const T& spin) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T horizontal_squared = v_air_disc(0) * v_air_disc(0) + v_air_disc(1) * v_air_disc(1);
    const T tip_speed = spin * T(tip_radius_);  // r R, signed
    const T q_squared = horizontal_squared + v_air_disc(2) * v_air_disc(2) + tip_speed * tip_speed;
    LinearizedAveragedLoads<T> out;
    const Vector3<T> zero = Vector3<T>::Zero();
    out.at_rest = {zero, zero};
    out.force_p = out.force_q = out.torque_p = out.torque_q = zero;
    if (ScalarPart(q_squared) < 1e-24) return out;  // at rest in still air: no load
    const T q = sqrt(q_squared);
    // The turn psi that puts V's horizontal part on x (any turn when it is zero).
    T cos_psi(1), sin_psi(0), horizontal(0);
    if (ScalarPart(horizontal_squared) > 1e-24) {
      horizontal = sqrt(horizontal_squared);
      cos_psi = v_air_disc(0) / horizontal;
      sin_psi = v_air_disc(1) / horizontal;
    }
    const T a = atan2(horizontal, T(spin_sign_) * tip_speed);
    const T b = atan2(v_air_disc(2), sqrt(horizontal_squared + tip_speed * tip_speed));
    const std::array<T, kValues> g = Interpolate<T>(a, b);
    // Back from the turned frame: vectors turn by +psi about z.
    const auto turn = [&](const T& x, const T& y, const T& z) {
      return Vector3<T>(cos_psi * x - sin_psi * y, sin_psi * x + cos_psi * y, z);
    };
    out.at_rest.force_body = q_squared * turn(g[0], g[1], g[2]);
    out.at_rest.torque_body = q_squared * turn(g[3], g[4], g[5]);
    // d/dp' and d/dq' in the turned frame, then (p', q') = turn(-psi) (p, q).
    const Vector3<T> fp = q * turn(g[6], g[7], g[8]), fq = q * turn(g[9], g[10], g[11]);
    const Vector3<T> mp = q * turn(g[12], g[13], g[14]), mq = q * turn(g[15], g[16], g[17]);
    out.force_p = cos_psi * fp - sin_psi * fq;
    out.force_q = sin_psi * fp + cos_psi * fq;
    out.torque_p = cos_psi * mp - sin_psi * mq;
    out.torque_q = sin_psi * mp + cos_psi * mq;
    return out;
  }

  int advance_nodes() const { return advance_nodes_; }
  int inflow_nodes() const { return inflow_nodes_; }

 private:
  // Per node: force, torque (6), then d(force, torque)/dp' (6) and d/dq' (6), all at q = 1.
  static constexpr int kValues = 18;

  // Catmull-Rom weights of the four nodes around t in [0, 1).
  template <typename T>
  static std::array<T, 4> Weights(const T& t) {
    const T t2 = t * t, t3 = t2 * t;
    return {T(0.5) * (-t3 + T(2) * t2 - t), T(0.5) * (T(3) * t3 - T(5) * t2 + T(2)),
            T(0.5) * (T(-3) * t3 + T(4) * t2 + t), T(0.5) * (t3 - t2)};
  }

  template <typename T>
  std::array<T, kValues> Interpolate(const T& a, const T& b) const {
    const auto locate = [](const T& x, double x0, double step, int n, int* i) {
      const double cell = std::clamp((ScalarPart(x) - x0) / step, 0.0, n - 1.000001);
      *i = std::min(static_cast<int>(cell), n - 2);
      return (x - T(x0)) * T(1.0 / step) - T(static_cast<double>(*i));
    };
    int ia = 0, ib = 0;
    const std::array<T, 4> wa = Weights<T>(locate(a, 0.0, advance_step_, advance_nodes_, &ia));
    const std::array<T, 4> wb = Weights<T>(locate(b, -kHalfPi, inflow_step_, inflow_nodes_, &ib));
    std::array<T, kValues> out;
    out.fill(T(0));
    for (int da = 0; da < 4; ++da) {
      const int na = std::clamp(ia - 1 + da, 0, advance_nodes_ - 1);
      for (int db = 0; db < 4; ++db) {
        const int nb = std::clamp(ib - 1 + db, 0, inflow_nodes_ - 1);
        const T w = wa[da] * wb[db];
        const std::array<double, kValues>& v = values_[na * inflow_nodes_ + nb];
        for (int k = 0; k < kValues; ++k) out[k] += w * T(v[k]);
      }
    }
    return out;
  }

  static constexpr double kHalfPi = 1.5707963267948966;
  double tip_radius_;
  double spin_sign_;
  int advance_nodes_;
  int inflow_nodes_;
  double advance_step_;
  double inflow_step_;
  std::vector<std::array<double, kValues>> values_;
};

}  // namespace boomerang

#endif  // BOOMERANG_AERO_AVERAGED_LOAD_TABLE_H_
