// How much a throw scatters from throw to throw (the [dispersion] section of a problem file):
// one standard deviation per throw parameter and for the wind, optional gusts, and how many
// Monte Carlo samples to draw with which seed. Every field is SI (metres, m/s) and radians; the
// problem-file reader converts the file's degrees and rev/s. The default scatters nothing.
#ifndef BOOMERANG_OPTIONS_DISPERSION_SPEC_H_
#define BOOMERANG_OPTIONS_DISPERSION_SPEC_H_

#include <cstdint>
#include <optional>
#include <string>

#include "boomerang/core/integrator_tolerance.h"

namespace boomerang {

struct DispersionSpec {
  // Standard deviations of independent Gaussian errors added to the nominal throw.
  double release_height_sd = 0.0;  // [m]
  double speed_sd = 0.0;           // [m/s]
  double elevation_sd = 0.0;       // [rad]
  double azimuth_sd = 0.0;         // [rad]
  double layover_sd = 0.0;         // [rad]; no effect (an error) with attitude_zxz
  double pitch_sd = 0.0;           // [rad]; no effect (an error) with attitude_zxz
  double spin_rate_sd = 0.0;       // [rad/s]
  // The steady wind of each throw: its speed and the azimuth it blows from scatter. A speed
  // error that makes the speed negative turns the wind round (the air velocity stays linear in
  // the error, which keeps the linearisation honest).
  double wind_speed_sd = 0.0;      // [m/s]
  double wind_direction_sd = 0.0;  // [rad]
  // Gusts: the dynamics has steady air only, so a gust is modelled as a random CONSTANT extra
  // air velocity for the whole of one throw, isotropic in the horizontal (this standard
  // deviation per horizontal axis) and vertical. Turbulence that varies during a flight is not
  // modelled.
  double gust_horizontal_sd = 0.0;  // [m/s] per horizontal axis (X and Y)
  double gust_vertical_sd = 0.0;    // [m/s] along Z

  int samples = 1000;      // Monte Carlo throws; kMaxDispersionSamples at most.
  std::uint64_t seed = 1;  // Sample k depends only on (seed, k).
  // A return within this distance [m] of the catch point (in 3-D, at the closest approach) is
  // caught.
  double catch_radius = 2.0;
  // The dopri5 relative and absolute tolerance per step of every flight of a dispersion (the
  // nominal, the samples, the sensitivity flights), in place of simulation.tolerance. Its
  // figures are statistics, so the integration error need only be small against their sampling
  // error: unset, it is the loosest tolerance (in half decades) that moves the mean return point
  // and the RMS miss of the shipped sport boomerangs by less than a tenth of their standard
  // errors at 10 000 samples and changes no sample's verdict (docs/dispersion.md); it depends on
  // the model as the global stage's does (OptimizerOptions): the blade elements' loads pulse twice
  // a turn and keep the steps short, so kBladeElementIntegratorTolerance; the paper's and the
  // averaged loads are smooth, the steps grow long, so kSmoothLoadsIntegratorTolerance (measured
  // on the paper model; no shipped problem uses the averaged one). Resolved by
  // DispersionIntegratorTolerance (dispersion.h). Not used with RK4 (its step is fixed).
  std::optional<double> integrator_tolerance;
  static constexpr double kBladeElementIntegratorTolerance = 3e-5;
  static constexpr double kSmoothLoadsIntegratorTolerance = 1e-5;

  // True when at least one standard deviation is positive.
  bool HasScatter() const;
  // The standard deviations finite and >= 0, 1 <= samples <= kMaxDispersionSamples, catch
  // radius finite and > 0, integrator_tolerance unset or in [kMinIntegratorTolerance,
  // kMaxIntegratorTolerance].
  bool IsValid(std::string* error) const;
};

inline constexpr int kMaxDispersionSamples = 1'000'000;

}  // namespace boomerang

#endif  // BOOMERANG_OPTIONS_DISPERSION_SPEC_H_
