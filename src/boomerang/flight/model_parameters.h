// The parameters of the equations of motion that a fit or a design may free, in the scalar P of
// their derivatives: double for a flight whose model is given, a ceres::Jet for one that is
// differentiated with respect to them. The right-hand side (boomerang_dynamics.h) is templated
// on P beside the state's scalar T, so a parameter's derivative comes from the same code path as
// its value, not from a second flight (docs/architecture.md, "Model parameters as Jets").
//
// Here: the rigid body's mass and inertia, gravity, the wind, and the section's lift and drag
// scales (which the blade elements' loads are affine in, so their derivatives cost two more
// evaluations of the loads in double, BladeElementAerodynamics::LoadsWithScales). Not here yet:
// the polar's own coefficients and the geometry, which enter every station's loads inside the
// station loop (docs/architecture.md says what they need).
#ifndef BOOMERANG_FLIGHT_MODEL_PARAMETERS_H_
#define BOOMERANG_FLIGHT_MODEL_PARAMETERS_H_

#include <Eigen/Core>
#include <Eigen/LU>  // inverse
#include <cmath>
#include <type_traits>

#include "boomerang/aero/aerodynamic_loads.h"
#include "boomerang/core/scalar.h"
#include "boomerang/model/problem.h"

namespace boomerang {

template <typename P>
struct ModelParameters {
  P mass = P(0);  // [kg]
  // About G, body axes [kg m^2]; NaN until set, so that a forgotten inertia is refused
  // (BoomerangDynamicsWith) instead of flown.
  Eigen::Matrix<P, 3, 3> inertia_body = Eigen::Matrix<P, 3, 3>::Constant(P(NAN));
  P gravity = P(0);     // |g| [m/s^2], along -Z
  P wind_speed = P(0);  // [m/s], at the reference height
  P wind_from = P(0);   // [rad], as Environment::wind_from
  P lift_scale = P(1);  // AerodynamicsConfig::lift_scale
  P drag_scale = P(1);  // AerodynamicsConfig::drag_scale
};

// The scalar parts of p: every field of ModelParameters, once (a field added there is added here).
template <typename P>
ModelParameters<double> ScalarPartsOf(const ModelParameters<P>& p) {
  ModelParameters<double> d;
  d.mass = ScalarPart(p.mass);
  for (int i = 0; i < 9; ++i) d.inertia_body(i) = ScalarPart(p.inertia_body(i));
  d.gravity = ScalarPart(p.gravity);
  d.wind_speed = ScalarPart(p.wind_speed);
  d.wind_from = ScalarPart(p.wind_from);
  d.lift_scale = ScalarPart(p.lift_scale);
  d.drag_scale = ScalarPart(p.drag_scale);
  return d;
}

// What the right-hand side reads, derived once per flight from ModelParameters: the inverse
// mass and inertia, gravity's vector, the wind's mean and its value at the reference height.
template <typename P>
struct DynamicsTerms {
  P mass = P(0);
  P gravity = P(0);
  P inverse_mass = P(0);
  Eigen::Matrix<P, 3, 3> inertia;
  Eigen::Matrix<P, 3, 3> inverse_inertia;
  Eigen::Matrix<P, 3, 1> gravity_inertial;
  // Environment::WindVelocityAt's pieces: the wind varies with height (a power law, and a wind
  // that may not be zero), its mean and its velocity at the reference height, gust included.
  bool wind_varies_with_height = false;
  Eigen::Matrix<P, 3, 1> mean_wind;
  Eigen::Matrix<P, 3, 1> wind_at_reference;
  SectionScales<P> section_scales;
};

// The terms of parameters p in the air of environment (its profile, reference height, exponent
// and gust; its wind speed and direction are p's). For double they round as Environment's own
// MeanWindInertial and WindVelocityInertial do.
template <typename P>
DynamicsTerms<P> DynamicsTermsOf(const ModelParameters<P>& p, const Environment& environment) {
  using std::cos;
  using std::sin;
  DynamicsTerms<P> t;
  t.mass = p.mass;
  t.gravity = p.gravity;
  t.inverse_mass = P(1.0) / p.mass;
  t.inertia = p.inertia_body;
  t.inverse_inertia = p.inertia_body.inverse();
  t.gravity_inertial = Eigen::Matrix<P, 3, 1>(P(0.0), P(0.0), -p.gravity);
  // A free wind speed varies with height even where its value is zero: its derivative does.
  t.wind_varies_with_height = environment.wind_profile != WindProfile::kUniform &&
                              (!std::is_same_v<P, double> || ScalarPart(p.wind_speed) != 0.0);
  t.mean_wind = -p.wind_speed * Eigen::Matrix<P, 3, 1>(cos(p.wind_from), sin(p.wind_from), P(0.0));
  t.wind_at_reference = t.mean_wind + environment.gust_inertial.cast<P>();
  t.section_scales = {p.lift_scale, p.drag_scale};
  return t;
}

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_MODEL_PARAMETERS_H_
