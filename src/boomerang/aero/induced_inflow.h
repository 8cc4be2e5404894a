// The induced velocity of the boomerang's wake over the disc its arms sweep (docs/physics.md
// §11.2): momentum theory (Glauert's forward-flight relation) and Pitt-Peters' dynamic inflow.
// Templated on the scalar, so that the optimizer differentiates through them.
//
// Conventions. The disc is the body's x-y plane, its normal the body z (the lifting face's
// side); the thrust T is the aerodynamic force along z. U is G's velocity relative to the
// undisturbed air in body axes: U_in its in-plane part, U_z its normal part. The induced
// velocity v > 0 moves the air along -z (against the thrust), so the flow through the disc along
// -z is lambda = U_z + v. At a station r of the disc the inflow is
//   v(r) = v_0 + (v_fa (r . x') + v_lat (r . y')) / R,
// x' the downwind direction in the disc (-U_in / |U_in|), y' = z x x', R the disc radius: the
// uniform part and the fore-aft and lateral gradients, each the difference it makes at the rim.
#ifndef BOOMERANG_AERO_INDUCED_INFLOW_H_
#define BOOMERANG_AERO_INDUCED_INFLOW_H_

#include <cmath>

#include "boomerang/core/scalar.h"

namespace boomerang {

// Glauert's relation v sqrt(|U_in|^2 + (U_z + v)^2) = T / (2 rho A) for v, given
// k = T / (2 rho A) [m^2/s^2]: hover gives v = sign(T) sqrt(|k|), fast edgewise flight
// v = k / |U_in|. The root on the branch where the flow through the disc follows the induced
// flow (sign(v) (U_z + v) > 0 when U_in = 0), by Newton's method from a start that is exact in
// both limits.
template <typename T>
T GlauertInducedVelocity(const T& k, const T& u_in_squared, const T& u_z) {
  using std::abs;
  using std::sqrt;
  const T magnitude = sqrt(u_in_squared + u_z * u_z + T(abs(ScalarPart(k))) + T(1e-300));
  T v = k / magnitude;
  for (int i = 0; i < 30; ++i) {
    const T through = u_z + v;
    const T flow = sqrt(u_in_squared + through * through + T(1e-300));
    const T residual = v * flow - k;
    const T slope = flow + v * through / flow;
    // Beyond the vortex-ring corner the slope may vanish; the step is then held to the flow.
    if (!(std::abs(ScalarPart(slope)) > 1e-12 * std::abs(ScalarPart(flow)))) break;
    const T step = residual / slope;
    v -= step;
    if (std::abs(ScalarPart(step)) <= 1e-15 * (std::abs(ScalarPart(v)) + 1e-12)) break;
  }
  return v;
}

// Pitt-Peters (Peters & HaQuang 1988; Battipede 1999 for a boomerang) in dimensional form:
//   M dy/dt = f - rho A V L^-1 y,   y = (v_0, v_fa, v_lat) [m/s],
// M = rho R^3 diag(8/3, 16/45, 16/45), f = (T, Q . x' / R, Q . y' / R) with Q the first moment of
// the thrust about G (Q = (-tau_y, tau_x) for the aerodynamic torque tau), V = diag(V_T, V_m,
// V_m) the mass-flow parameters and L the gain matrix of the wake angle alpha (sin alpha =
// |lambda| / V_T), as Battipede prints it (his eq. 8, states (lambda_0, lambda_s, lambda_c)):
//   L = [[1/2, -c, 0], [c, 4 sin(alpha) / (1 + sin(alpha)), 0], [0, 0, 4 / (1 + sin(alpha))]]
// in the order (v_0, v_fa, v_lat), c = (15 pi / 64) sqrt((1 - sin alpha) / (1 + sin alpha)).
// The fore-aft (cos psi) gradient is the one the skewed wake couples to v_0. Its steady state is
// y = L V^-1 f / (rho A): in axial flow (c = 0) v_0 = T / (2 rho A V_T), Glauert's relation, and
// with no moment v_fa / v_0 = 2 c V_m / V_T, Coleman's skewed-wake gradient.
//
// PittPetersDisc holds the constants of one disc in one air, computed once per boomerang: three
// of them are divisions that every right-hand side would otherwise repeat, in the unit that the
// blade elements' square roots and divisions also need. Each is written as the formulas use it,
// so the rates are the same bits as if it were computed in place.
struct PittPetersDisc {
  PittPetersDisc(double disc_radius, double air_density)
      : inverse_radius(1.0 / disc_radius),
        density_times_area(air_density * (3.141592653589793 * disc_radius * disc_radius)),
        uniform_rate_per_newton(3.0 /
                                (8.0 * (air_density * disc_radius * disc_radius * disc_radius))),
        gradient_rate_per_newton(
            45.0 / (16.0 * (air_density * disc_radius * disc_radius * disc_radius))) {}
  double inverse_radius = 0.0;            // 1 / R [1/m]
  double density_times_area = 0.0;        // rho pi R^2 [kg/m]
  double uniform_rate_per_newton = 0.0;   // 1 / M_00 = 3 / (8 rho R^3) [1/kg]
  double gradient_rate_per_newton = 0.0;  // 1 / M_11 = 45 / (16 rho R^3) [1/kg]
};

// The wake's side of Pitt-Peters, rho A (V_T, V_m, V_m) L^-1 y [N]: what the states y take away
// whatever the loads, from the in-plane airspeed squared, the normal airspeed U_z and the states.
// It needs no load, so the right-hand side computes it before the blade elements' loop, which
// then hides its square roots and divisions instead of waiting for them (docs/performance.md).
template <typename T>
struct PittPetersDamping {
  T uniform = T(0), fore_aft = T(0), lateral = T(0);
};

template <typename T>
PittPetersDamping<T> PittPetersWakeDamping(const PittPetersDisc& disc, const T& u_in_squared,
                                           const T& u_z, const T& v0, const T& v_fa,
                                           const T& v_lat) {
  using std::sqrt;
  const T lambda = u_z + v0;  // the flow through the disc along -z
  const T abs_lambda = T(ScalarPart(lambda) >= 0.0 ? lambda : T(-lambda));
  const T abs_v0 = T(ScalarPart(v0) >= 0.0 ? v0 : T(-v0));
  const T v_total_squared = u_in_squared + lambda * lambda + 1e-6;
  // V_T, and V_T cos(alpha) = sqrt(|U_in|^2 + 1e-6): two independent square roots, where
  // cos(alpha) = sqrt(1 - s^2) would wait for s and cancel in axial flow.
  const T v_total = sqrt(v_total_squared);
  const T v_total_cos_wake = sqrt(u_in_squared + 1e-6);
  // L^-1 of the (v_0, v_fa) block [[1/2, -c], [c, l_fa]], with K = 15 pi / 64, s = sin(alpha) =
  // |lambda| / V_T, c = K sqrt((1 - s) / (1 + s)) and l_fa = 4 s / (1 + s). Its determinant
  // l_fa / 2 + c^2 = D / (1 + s), D = K^2 + (2 - K^2) s, rises from 0.54 edgewise to 1 in axial
  // flow, so the inverse [[4 s, K cos], [-K cos, (1 + s) / 2]] / D stays bounded and no mode
  // turns stiff as the fore-aft gain vanishes edgewise: one division where the formulas have
  // four. Numerator and denominator times V_T give
  //   [[4 |lambda|, K V_T cos], [-K V_T cos, (V_T + |lambda|) / 2]] / (D V_T),
  // D V_T = K^2 V_T + (2 - K^2) |lambda|, which needs no 1 / V_T: the two divisions are
  // independent instead of one waiting for the other (3 ns of the right-hand side's 188,
  // docs/performance.md). The coupling is antisymmetric, so it does no work: the wake's damping
  // of the gradients is the diagonal (4 s, (1 + s) / 2) / D (times V_T, V_m), never negative.
  constexpr double kCoupling = 15.0 * 3.141592653589793 / 64.0;
  const T inverse_v_total = 1.0 / v_total;
  const T inverse_d_v_total =
      1.0 / (kCoupling * kCoupling * v_total + (2.0 - kCoupling * kCoupling) * abs_lambda);
  // Peters' V = (mu^2 + lambda (lambda + lambda_i)) / V_T, with magnitudes so that it stays
  // positive when the free stream passes up through the disc against the induced flow, as it
  // does through a boomerang's: 2 v_0 in hover, V_T in edgewise flight.
  const T v_mass = (u_in_squared + lambda * lambda + abs_lambda * abs_v0) * inverse_v_total;
  const T i00 = (4.0 * abs_lambda) * inverse_d_v_total;
  const T i01 = (kCoupling * v_total_cos_wake) * inverse_d_v_total;
  const T i11 = (0.5 * (v_total + abs_lambda)) * inverse_d_v_total;
  const double rho_a = disc.density_times_area;
  // l_lat = 4 / (1 + s).
  return {(rho_a * v_total) * (i00 * v0 + i01 * v_fa), (rho_a * v_mass) * (i11 * v_fa - i01 * v0),
          (rho_a * v_mass) * (v_lat * (0.25 * (1.0 + abs_lambda * inverse_v_total)))};
}

// dy/dt = M^-1 (f - damping), given the thrust and the thrust's fore-aft and lateral first
// moments over R (f_fa, f_lat) [N], and the wake's damping of the states (PittPetersWakeDamping).
template <typename T>
void PittPetersRates(const PittPetersDisc& disc, const T& thrust, const T& f_fa, const T& f_lat,
                     const PittPetersDamping<T>& damping, T* dv0, T* dv_fa, T* dv_lat) {
  *dv0 = (thrust - damping.uniform) * disc.uniform_rate_per_newton;
  *dv_fa = (f_fa - damping.fore_aft) * disc.gradient_rate_per_newton;
  *dv_lat = (f_lat - damping.lateral) * disc.gradient_rate_per_newton;
}

}  // namespace boomerang

#endif  // BOOMERANG_AERO_INDUCED_INFLOW_H_
