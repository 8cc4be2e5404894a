// The library's source of elapsed time, for its wall-clock limits (optimize.max_time_s,
// simulation.max_wall_time_s). An interface rather than std::chrono::steady_clock itself so that
// a caller, and above all a test, can run the library on simulated time: how a limit binds is
// then the same on an idle machine and on a loaded one.
#ifndef BOOMERANG_CORE_CLOCK_H_
#define BOOMERANG_CORE_CLOCK_H_

namespace boomerang {

class Clock {
 public:
  virtual ~Clock() = default;
  // Seconds since an arbitrary fixed origin; never decreases. Called from several threads at once,
  // so implementations must be thread-safe.
  virtual double Seconds() const = 0;
};

// The wall clock: std::chrono::steady_clock.
const Clock& SteadyClock();

}  // namespace boomerang

#endif  // BOOMERANG_CORE_CLOCK_H_
