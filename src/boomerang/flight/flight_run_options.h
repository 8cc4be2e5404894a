// What a caller asks of one flight besides the problem: samples or not, where to end, when to
// stop early (a deadline, an interrupt) and whom to tell how far it has got. Plain data, so that
// the simulator's front door (simulation.h) needs neither the integrator nor the dynamics.
#ifndef BOOMERANG_FLIGHT_FLIGHT_RUN_OPTIONS_H_
#define BOOMERANG_FLIGHT_FLIGHT_RUN_OPTIONS_H_

#include <functional>
#include <vector>

#include "boomerang/core/stop_condition.h"

namespace boomerang {

// How far a flight in progress has got, for progress displays.
struct FlightProgress {
  double flight_time = 0.0;  // Simulated time reached [s].
  long steps = 0;            // Integrator steps so far, accepted and rejected.
};

struct FlightRunOptions {
  bool record_samples = true;   // Fill FlightResult::samples every output_interval.
  bool stop_at_return = false;  // End at the return point instead of flying on to the ground.
  // Checked after every kStopCheckInterval steps (so that a wall-clock limit or a Ctrl-C reaches
  // into a single long flight): the run then ends with kDeadlinePassed or kInterrupted.
  StopCondition stop;
  // Called after every kStopCheckInterval steps, on the flight's thread; may be empty.
  std::function<void(const FlightProgress&)> progress;
  // Times [s], ascending, at which the integrator keeps the whole state (FlightRun::states,
  // flight_integrator.h): a fit's observation times. Those after the flight's end are not kept.
  std::vector<double> state_times;

  static constexpr long kStopCheckInterval = 256;
};

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_FLIGHT_RUN_OPTIONS_H_
