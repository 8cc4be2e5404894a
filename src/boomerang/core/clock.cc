#include "boomerang/core/clock.h"

#include <chrono>

namespace boomerang {
namespace {

class SteadyClockImpl final : public Clock {
 public:
  double Seconds() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

}  // namespace

const Clock& SteadyClock() {
  static const SteadyClockImpl clock;
  return clock;
}

}  // namespace boomerang
