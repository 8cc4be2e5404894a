// A clock for tests of time limits: time passes only when the test says so, or by a fixed step
// at every reading, so that how a limit binds depends on the work done, never on the machine's
// speed or load.
#ifndef BOOMERANG_TESTS_SIMULATED_CLOCK_H_
#define BOOMERANG_TESTS_SIMULATED_CLOCK_H_

#include <atomic>

#include "boomerang/core/clock.h"

namespace boomerang::testing {

class SimulatedClock final : public Clock {
 public:
  // Every reading first advances the time by `step_per_reading` [s] (0: only Advance does).
  explicit SimulatedClock(double step_per_reading = 0.0) : step_(step_per_reading) {}

  double Seconds() const override {
    readings_.fetch_add(1, std::memory_order_relaxed);
    return now_.fetch_add(step_, std::memory_order_relaxed) + step_;
  }
  void Advance(double seconds) { now_.fetch_add(seconds, std::memory_order_relaxed); }
  // The time without reading the clock (and without advancing it).
  double Peek() const { return now_.load(std::memory_order_relaxed); }
  long readings() const { return readings_.load(std::memory_order_relaxed); }

 private:
  double step_;
  mutable std::atomic<double> now_{0.0};
  mutable std::atomic<long> readings_{0};
};

}  // namespace boomerang::testing

#endif  // BOOMERANG_TESTS_SIMULATED_CLOCK_H_
