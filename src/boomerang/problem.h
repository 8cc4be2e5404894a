// A complete simulation problem: the boomerang, its aerodynamics, the air, the throw, the
// integrator settings and the catch point. Every field is SI (metres, kilograms, seconds) and
// radians; the problem-file reader converts the file's degrees and rev/s. Defaults are the
// paper's boomerang (model.md §3) thrown the usual way, so a default Problem flies.
#ifndef BOOMERANG_PROBLEM_H_
#define BOOMERANG_PROBLEM_H_

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "boomerang/dispersion_spec.h"
#include "boomerang/optimizer_options.h"

namespace boomerang {

// The paper's two-wing boomerang (model.md §3): two arms at right angles joined by a square elbow.
struct TwoWingShape {
  double arm_length = 0.40;     // L [m], inner corner to tip.
  double arm_width = 0.05;      // l [m], the chord.
  double thickness = 0.004;     // e [m]; only the drag reference area l*e uses it.
  double areal_density = 2.56;  // sigma [kg/m^2].
};

enum class AerodynamicModel { kPaper };
enum class LiftCurve {
  kConstant,  // C_L = lift_coefficient whatever the angle of attack (the paper's runs).
  kHess,      // C_L = lift_coefficient + 2 pi sin(alpha) (Hess 1975, model.md [15]).
};

struct AerodynamicsConfig {
  AerodynamicModel model = AerodynamicModel::kPaper;
  double lift_coefficient = 0.4;  // C_L (C_L0 with the Hess lift curve), referred to the chord l.
  double drag_coefficient = 0.1;  // C_D, referred to the thickness e as in the paper.
  LiftCurve lift_curve = LiftCurve::kConstant;
};

struct Environment {
  double air_density = 1.225;  // rho [kg/m^3].
  double gravity = 9.81;       // |g| [m/s^2], acting along -Z.
  double wind_speed = 0.0;     // [m/s], uniform and constant.
  double wind_from = 0.0;      // [rad] azimuth the wind blows from, measured like the throw's
                               // azimuth (from X towards Y); the air moves towards wind_from + pi.
  // A steady extra air velocity [m/s], inertial, added to the wind: how a dispersion models one
  // throw's gust (constant over the flight; no file key).
  Eigen::Vector3d gust_inertial = Eigen::Vector3d::Zero();

  // The velocity of the air in the inertial frame: W = -w (cos chi, sin chi, 0) (model.md §7),
  // plus the gust.
  Eigen::Vector3d WindVelocityInertial() const;
};

// How the boomerang leaves the hand (model.md §7). Angles in radians, spin in rad/s.
struct ThrowParameters {
  double release_height = 1.5;  // Z of the release point P0 = (0, 0, h0) [m].
  double speed = 25.0;          // |V0| [m/s].
  double elevation = 0.0;       // gamma: angle of V0 above the horizon [rad].
  double azimuth = 0.0;         // psi: direction of V0 from X towards Y [rad].
  double layover = 0.0;         // phi: 0 = plane vertical, upper face left; pi/2 = flat [rad].
  double spin_rate = 2.0 * 3.141592653589793 * 10.0;  // omega_3 at release [rad/s].
  double spin_phase = 0.0;  // theta0: angle from the velocity to body x, in the plane [rad].
  double pitch = 0.0;       // p: nose-up turn of the plane about d x z; alpha0 = p [rad].
  // The paper's way: ZXZ Euler angles (beta, i, theta) of R_bi. When set, layover, spin_phase and
  // pitch are ignored and the velocity direction is still elevation/azimuth.
  std::optional<Eigen::Vector3d> attitude_zxz;
};

// The eight continuous throw parameters, in SI and radians, as one indexable vector: the
// optimizer frees any subset of them.
enum class ThrowParameter {
  kReleaseHeight,
  kSpeed,
  kElevation,
  kAzimuth,
  kLayover,
  kSpinRate,
  kSpinPhase,
  kPitch,
};
inline constexpr int kThrowParameterCount = 8;

enum class IntegratorType {
  kRk4,             // Classical fourth-order Runge-Kutta with a fixed step.
  kDormandPrince5,  // Adaptive Dormand-Prince 5(4), error control and dense output.
};

struct SimulationOptions {
  IntegratorType integrator = IntegratorType::kDormandPrince5;
  double time_step = 1e-3;        // RK4 step; the first trial step of dopri5 [s].
  double tolerance = 1e-8;        // dopri5 relative and absolute tolerance per step.
  double max_time = 20.0;         // The flight is cut off here [s].
  double output_interval = 0.01;  // Spacing of the recorded samples [s], from the dense output.
  long max_steps = 2'000'000;     // Work budget: a run that needs more ends with a reason.
};

struct Objective {
  // Where the thrower wants to catch it [m]; by default the release point (0, 0, h0).
  std::optional<Eigen::Vector3d> catch_point;
  // Weight [s] of the ground speed at the return point in the optimizer's residuals: > 0 asks for
  // a gentle return, traded against the miss at (weight x speed) metres per metre of miss.
  double catch_speed_weight = 0.0;
  // Robust optimization (docs/dispersion.md): minimise the expected squared miss over
  // robust_samples common random samples of the problem's [dispersion] scatter instead of the
  // miss of the exact throw.
  bool robust = false;
  int robust_samples = 16;
};

// The catch point for a throw released at release_height: the objective's, or by default the
// release point (0, 0, h0), which moves with a free release height. Templated so that the
// optimizer differentiates through it.
template <typename T>
Eigen::Matrix<T, 3, 1> CatchPointFor(const Objective& objective, const T& release_height) {
  if (objective.catch_point) return objective.catch_point->cast<T>();
  return Eigen::Matrix<T, 3, 1>(T(0), T(0), release_height);
}

// A closed interval of one free throw parameter, in SI units and radians.
struct ParameterBounds {
  double lower = 0.0;
  double upper = 0.0;
};

// What the optimizer may change and what a throw must satisfy to count (model.md §8).
struct OptimizationSpec {
  // One entry per ThrowParameter; a parameter with bounds is free, one without keeps its
  // [throw] value exactly (it is not handed to the optimizers at all).
  std::array<std::optional<ParameterBounds>, kThrowParameterCount> bounds;
  double min_range = 10.0;                // The outbound leg must reach this far [m].
  std::optional<double> max_height;       // The flight must stay below [m].
  std::optional<double> min_flight_time;  // The return must take at least [s].
  std::optional<double> max_catch_speed;  // Ground speed at the return point at most [m/s].

  int FreeParameterCount() const;
};

struct Problem {
  std::string name;         // For reports: the problem file's stem, or set in code.
  std::string description;  // One line for people (the file's top-level `description`).
  TwoWingShape boomerang;
  AerodynamicsConfig aerodynamics;
  Environment environment;
  ThrowParameters throw_parameters;
  SimulationOptions simulation;
  Objective objective;
  OptimizationSpec optimization;
  OptimizerOptions optimizer;  // How to search: the file's [optimize] solver settings.
  DispersionSpec dispersion;   // How throws scatter: the file's [dispersion] section.

  // The catch point, with the default applied.
  Eigen::Vector3d CatchPoint() const;
};

}  // namespace boomerang

#endif  // BOOMERANG_PROBLEM_H_
