#include "boomerang/flight/simulation.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "boomerang/body/planform.h"
#include "boomerang/core/integrator_tolerance.h"
#include "boomerang/flight/boomerang_dynamics.h"
#include "boomerang/flight/flight_integrator.h"
#include "boomerang/model/throw_state.h"

namespace boomerang {

bool CanFly(const BoomerangShape& shape, std::string* error) {
  const auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  const Planform planform(shape);
  const double areal_density = planform.mass() / planform.area();
  if (!(areal_density >= kMinArealDensity)) {
    return fail(fmt::format(
        "a boomerang of {:.3g} kg over {:.3g} m^2 is {:.3g} kg/m^2, lighter than any sheet a "
        "boomerang is made of: at least {} kg/m^2 (tissue paper is about 0.012); its own lift "
        "would fling it at once (boomerang.mass or boomerang.areal_density)",
        planform.mass(), planform.area(), areal_density, kMinArealDensity));
  }
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(planform.inertia_body()).eigenvalues();
  const double radius = kMinGyrationFraction * planform.tip_radius();
  const double least = planform.mass() * radius * radius;
  if (!(moments.minCoeff() >= least)) {
    return fail(fmt::format(
        "the inertia's smallest principal moment {:.3g} kg m^2 is below {:.3g} kg m^2, the mass "
        "{:.3g} kg at a thousandth of the tip radius {:.3g} m: no body of that mass and size "
        "turns so easily, and its flight would diverge at once (boomerang.inertia_diagonal)",
        moments.minCoeff(), least, planform.mass(), planform.tip_radius()));
  }
  return true;
}

bool IsValid(const Problem& p, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!BoomerangDynamics::IsValid(p.boomerang, p.aerodynamics, error)) return false;
  if (!CanFly(p.boomerang, error)) return false;
  const auto& e = p.environment;
  if (!(e.air_density >= 0.0) || !std::isfinite(e.air_density) || !std::isfinite(e.gravity) ||
      !std::isfinite(e.wind_speed) || !std::isfinite(e.wind_from) || !e.gust_inertial.allFinite()) {
    return fail("environment values must be finite, with air_density >= 0");
  }
  if (e.wind_profile == WindProfile::kPowerLaw &&
      (!(e.wind_reference_height > 0.0) || !std::isfinite(e.wind_reference_height) ||
       !(e.wind_exponent >= 0.0 && e.wind_exponent <= 1.0))) {
    return fail("the wind power law needs a reference height > 0 and an exponent in [0, 1]");
  }
  for (double v : ToThrowVector(p.throw_parameters)) {
    if (!std::isfinite(v)) return fail("throw parameters must be finite");
  }
  if (p.throw_parameters.attitude_zxz && !p.throw_parameters.attitude_zxz->allFinite()) {
    return fail("attitude_zxz must be finite");
  }
  const auto& s = p.simulation;
  if (!(s.time_step > 0.0) || !std::isfinite(s.time_step)) return fail("time_step must be > 0");
  if (!IsValidIntegratorTolerance(s.integrator_tolerance)) {
    return fail(fmt::format("tolerance = {} must be in [{}, {}]", s.integrator_tolerance,
                            kMinIntegratorTolerance, kMaxIntegratorTolerance));
  }
  if (!(s.max_time > 0.0) || !std::isfinite(s.max_time)) return fail("max_time must be > 0");
  if (!(s.output_interval > 0.0) || !std::isfinite(s.output_interval)) {
    return fail("output_interval must be > 0");
  }
  if (s.max_steps < 1) return fail("max_steps must be >= 1");
  if (s.max_wall_time && !(*s.max_wall_time > 0.0)) return fail("max_wall_time must be > 0");
  if (p.objective.catch_point && !p.objective.catch_point->allFinite()) {
    return fail("catch_point must be finite");
  }
  return true;
}

double RecordedSampleBound(const SimulationOptions& settings) {
  return settings.max_time / settings.output_interval + 2.0;
}

bool CanRecordSamples(const SimulationOptions& settings, std::string* error) {
  const double samples = RecordedSampleBound(settings);
  if (samples <= kMaxRecordedSamples) return true;
  if (error != nullptr) {
    *error = fmt::format(
        "simulation.max_time = {} s over simulation.output_interval = {} s: the flight's "
        "trajectory would keep up to {:.0f} samples, and at most {:.0f} (about {:.0f} MB) can be "
        "kept; raise output_interval or lower max_time (a flight with no trajectory output keeps "
        "none)",
        settings.max_time, settings.output_interval, std::floor(samples), kMaxRecordedSamples,
        kMaxRecordedSamples * static_cast<double>(sizeof(FlightSample)) / 1e6);
  }
  return false;
}

FlightResult Simulate(const Problem& problem, const FlightRunOptions& run_options) {
  std::string error;
  if (!IsValid(problem, &error)) throw std::invalid_argument("Simulate: " + error);
  if (run_options.record_samples && !CanRecordSamples(problem.simulation, &error)) {
    throw std::invalid_argument("Simulate: " + error);
  }
  FlightRunOptions run = run_options;
  if (problem.simulation.max_wall_time) {
    // The earlier of the caller's deadline and this flight's own limit, on the caller's clock.
    const Clock& clock = run.stop.clock != nullptr ? *run.stop.clock : SteadyClock();
    const double own = clock.Seconds() + *problem.simulation.max_wall_time;
    if (run.stop.clock == nullptr || own < run.stop.deadline_s) {
      run.stop.clock = &clock;
      run.stop.deadline_s = own;
    }
  }
  const BoomerangDynamics dynamics(problem.boomerang, problem.aerodynamics, problem.environment);
  FlightIntegrator<double> integrator(dynamics, problem.CatchPoint(), problem.simulation, run);
  return integrator.Run(InitialState(problem.throw_parameters, problem.boomerang.handedness))
      .result;
}

}  // namespace boomerang
