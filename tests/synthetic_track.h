// Synthetic observed tracks for the fit's tests: a problem flown with known values of its keys,
// its positions kept at 50 samples per second, with seeded Gaussian noise or none.
#ifndef BOOMERANG_TESTS_SYNTHETIC_TRACK_H_
#define BOOMERANG_TESTS_SYNTHETIC_TRACK_H_

#include <fmt/format.h>

#include <random>
#include <string>

#include "boomerang/flight/boomerang_dynamics.h"
#include "boomerang/flight/flight_integrator.h"
#include "boomerang/io/observed_track.h"
#include "boomerang/model/throw_state.h"
#include "test_problems.h"

namespace boomerang::testing {

// The Azuma V on the blade elements with Pitt-Peters' inflow, flown by RK4 with a fixed step (the
// fit's Jacobian is then that of the very flight) for 1.5 s: short, so that a fit takes about a
// second, and long enough for the loads to have bent the path by metres.
inline Problem FitTestProblem() {
  Problem p = AzumaVShapeProblem();
  p.simulation.integrator = IntegratorType::kRk4;
  p.simulation.time_step = 2e-3;
  p.simulation.max_time = 1.5;
  return p;
}

// The problem's flight seen at 50 samples per second from 0.02 s to max_time: x_m, y_m, z_m, each
// with independent Gaussian noise of noise_m (0: none) from a generator seeded with seed.
inline ObservedTrack SyntheticTrack(const Problem& truth, double noise_m, unsigned seed = 1) {
  ObservedTrack track;
  track.source = "synthetic";
  track.columns = {ObservedColumn::kX, ObservedColumn::kY, ObservedColumn::kZ};
  constexpr double kSampleInterval = 0.02;  // 50 samples per second
  for (int k = 1; k * kSampleInterval <= truth.simulation.max_time + 1e-12; ++k) {
    track.times_s.push_back(k * kSampleInterval);
  }
  const BoomerangDynamics dynamics(truth.boomerang, truth.aerodynamics, truth.environment);
  FlightRunOptions run;
  run.record_samples = false;
  run.state_times = track.times_s;
  const FlightRun<double> flown =
      FlightIntegrator<double>(dynamics, truth.CatchPoint(), truth.simulation, run)
          .Run(InitialState(truth.throw_parameters, truth.boomerang.handedness));
  std::mt19937 generator(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (const StateVector<double>& x : flown.states) {
    track.values.push_back({x(0) + noise_m * noise(generator), x(1) + noise_m * noise(generator),
                            x(2) + noise_m * noise(generator)});
  }
  track.times_s.resize(track.values.size());
  return track;
}

// The track as an observed CSV.
inline std::string TrackCsv(const ObservedTrack& track) {
  std::string text = "t_s";
  for (ObservedColumn c : track.columns) text += fmt::format(",{}", ObservedColumnName(c));
  text += "\n";
  for (std::size_t row = 0; row < track.times_s.size(); ++row) {
    text += fmt::format("{:.17g}", track.times_s[row]);
    for (double v : track.values[row]) text += fmt::format(",{:.17g}", v);
    text += "\n";
  }
  return text;
}

}  // namespace boomerang::testing

#endif  // BOOMERANG_TESTS_SYNTHETIC_TRACK_H_
