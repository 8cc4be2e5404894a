// The valid range of a dopri5 integrator tolerance (the relative and absolute error allowed per
// step), one rule for every place that takes one: simulation.tolerance, the optimizer's stage
// tolerances and the dispersion's.
#ifndef BOOMERANG_CORE_INTEGRATOR_TOLERANCE_H_
#define BOOMERANG_CORE_INTEGRATOR_TOLERANCE_H_

#include <cmath>

namespace boomerang {

// Below 1e-14 the steps' error estimates are rounding noise of the state (about 1e-16 of it)
// and the step control can no longer meet the tolerance; above 1e-2 a step may lose a percent of
// the spin per step and the flight is not a boomerang's.
inline constexpr double kMinIntegratorTolerance = 1e-14;
inline constexpr double kMaxIntegratorTolerance = 1e-2;

// True for a finite tolerance in [kMinIntegratorTolerance, kMaxIntegratorTolerance].
inline bool IsValidIntegratorTolerance(double tolerance) {
  return std::isfinite(tolerance) && tolerance >= kMinIntegratorTolerance &&
         tolerance <= kMaxIntegratorTolerance;
}

}  // namespace boomerang

#endif  // BOOMERANG_CORE_INTEGRATOR_TOLERANCE_H_
