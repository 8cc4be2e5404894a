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
struct PittPetersInputs {
  double disc_radius = 0.0;  // R [m]
  double air_density = 0.0;  // rho [kg/m^3]
};

// dy/dt for inflow states y, given the thrust, the thrust's fore-aft and lateral first moments
// over R (f_fa, f_lat) [N], the in-plane airspeed squared and the normal airspeed U_z.
template <typename T>
void PittPetersRates(const PittPetersInputs& in, const T& thrust, const T& f_fa, const T& f_lat,
                     const T& u_in_squared, const T& u_z, const T& v0, const T& v_fa,
                     const T& v_lat, T* dv0, T* dv_fa, T* dv_lat) {
  using std::abs;
  using std::sqrt;
  const double area = 3.141592653589793 * in.disc_radius * in.disc_radius;
  const T lambda = u_z + v0;  // the flow through the disc along -z
  const T v_total = sqrt(u_in_squared + lambda * lambda + T(1e-6));
  // Three divisions where the formulas have nine: they sit on the right-hand side's critical path.
  const T inverse_v_total = T(1) / v_total;
  const T abs_lambda = T(ScalarPart(lambda) >= 0.0 ? lambda : T(-lambda));
  const T abs_v0 = T(ScalarPart(v0) >= 0.0 ? v0 : T(-v0));
  // Peters' V = (mu^2 + lambda (lambda + lambda_i)) / V_T, with magnitudes so that it stays
  // positive when the free stream passes up through the disc against the induced flow, as it
  // does through a boomerang's: 2 v_0 in hover, V_T in edgewise flight.
  const T v_mass = (u_in_squared + lambda * lambda + abs_lambda * abs_v0) * inverse_v_total;
  const T s = abs_lambda * inverse_v_total;  // sin of the wake angle, in [0, 1)
  const T inverse_one_plus_s = T(1) / (T(1) + s);
  const T coupling = T(15.0 * 3.141592653589793 / 64.0) * sqrt((T(1) - s) * inverse_one_plus_s);
  const T l_fa = T(4) * s * inverse_one_plus_s;
  const T inverse_l_lat = (T(1) + s) * T(0.25);  // l_lat = 4 / (1 + s)
  // L^-1 of the (v_0, v_fa) block [[1/2, -c], [c, l_fa]]. Its determinant
  // l_fa / 2 + c^2 = [(15 pi / 64)^2 + (2 - (15 pi / 64)^2) s] / (1 + s) rises from 0.54 edgewise
  // to 1 in axial flow, so the inverse stays bounded and no mode turns stiff as the fore-aft gain
  // vanishes edgewise. The coupling is antisymmetric, so it does no work: the wake's damping of
  // the gradients is the diagonal diag(l_fa, 1/2) / det (times V_T, V_m), never negative.
  const T inverse_det = T(1) / (T(0.5) * l_fa + coupling * coupling);
  const T i00 = l_fa * inverse_det, i01 = coupling * inverse_det;
  const T i10 = -coupling * inverse_det, i11 = T(0.5) * inverse_det;
  const T rho_a = T(in.air_density * area);
  const T d0 = rho_a * v_total * (i00 * v0 + i01 * v_fa);
  const T d1 = rho_a * v_mass * (i10 * v0 + i11 * v_fa);
  const T d2 = rho_a * v_mass * v_lat * inverse_l_lat;
  const double r3 = in.air_density * in.disc_radius * in.disc_radius * in.disc_radius;
  *dv0 = (thrust - d0) * T(3.0 / (8.0 * r3));
  *dv_fa = (f_fa - d1) * T(45.0 / (16.0 * r3));
  *dv_lat = (f_lat - d2) * T(45.0 / (16.0 * r3));
}

}  // namespace boomerang

#endif  // BOOMERANG_AERO_INDUCED_INFLOW_H_
