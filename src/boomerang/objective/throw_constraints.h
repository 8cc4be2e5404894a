// The constraints of [optimize] as one table (model.md §8): each row the flight figure it bounds,
// on which side, how its violation is scaled into a residual in metres, and how it is put in
// words. The objective's hinge residuals (throw_objective.h), the judge of a throw
// (DescribeConstraintViolations), the family's margins (family/return_conditions.h) and the
// optimizer's check that the limits are finite all read this table, so that a new constraint is a
// new row here (and, for a figure no row bounds yet, a new ThrowFigure read in the two
// ThrowFiguresOf below).
#ifndef BOOMERANG_OBJECTIVE_THROW_CONSTRAINTS_H_
#define BOOMERANG_OBJECTIVE_THROW_CONSTRAINTS_H_

#include <array>
#include <optional>
#include <string_view>

#include "boomerang/core/scalar.h"
#include "boomerang/flight/flight_integrator.h"
#include "boomerang/flight/flight_result.h"
#include "boomerang/model/problem.h"

namespace boomerang {

inline constexpr double kFlightTimeResidualScale = 10.0;  // [m/s]
inline constexpr double kCatchSpeedResidualScale = 1.0;   // [s]

// The figures of a flight that a constraint may bound.
enum class ThrowFigure { kOutboundRange, kMaxHeight, kReturnTime, kCatchSpeed };
inline constexpr int kThrowFigureCount = 4;
template <typename T>
using ThrowFigures = std::array<T, kThrowFigureCount>;

// The figures of a run on T: `catch_speed` is |V(t*)| as the objective computes it (with a
// derivative defined at rest).
template <typename T>
ThrowFigures<T> ThrowFiguresOf(const FlightRun<T>& run, const T& catch_speed) {
  return {run.outbound_range, run.max_height, run.return_time, catch_speed};
}

// The same figures of a finished flight, in double.
inline ThrowFigures<double> ThrowFiguresOf(const FlightResult& flight) {
  return {flight.outbound_range, flight.max_height, flight.return_point.time,
          flight.return_point.ground_speed};
}

struct ThrowConstraint {
  enum class Side { kAtLeast, kAtMost };
  std::string_view key;  // its [optimize] key
  ThrowFigure figure;
  Side side;
  double residual_scale;  // the residual [m] per unit of violation
  // Its limit in SI units; unset when the problem does not ask for it.
  std::optional<double> (*limit)(const OptimizationSpec& spec);
  // A broken constraint in words: "<wording> <figure> <unit> (<key> <limit> <unit>)".
  std::string_view wording;
  std::string_view unit;

  // How far the figure is on the wrong side of `limit` (negative when it holds), in its unit.
  template <typename T>
  T Violation(const T& figure_value, double limit_value) const {
    return side == Side::kAtLeast ? T(limit_value) - figure_value : figure_value - T(limit_value);
  }
};

// In the order of their residuals (the layout at the top of throw_objective.h).
inline constexpr std::array<ThrowConstraint, 4> kThrowConstraints = {{
    {"min_range", ThrowFigure::kOutboundRange, ThrowConstraint::Side::kAtLeast, 1.0,
     [](const OptimizationSpec& s) { return std::optional<double>(s.min_range); },
     "it goes out only", "m"},
    {"max_height", ThrowFigure::kMaxHeight, ThrowConstraint::Side::kAtMost, 1.0,
     [](const OptimizationSpec& s) { return s.max_height; }, "it climbs to", "m"},
    {"min_flight_time", ThrowFigure::kReturnTime, ThrowConstraint::Side::kAtLeast,
     kFlightTimeResidualScale, [](const OptimizationSpec& s) { return s.min_flight_time; },
     "it returns after", "s"},
    {"max_catch_speed", ThrowFigure::kCatchSpeed, ThrowConstraint::Side::kAtMost,
     kCatchSpeedResidualScale, [](const OptimizationSpec& s) { return s.max_catch_speed; },
     "it arrives at", "m/s"},
}};

// The number of constraints `spec` asks for: one hinge residual each.
inline int ActiveConstraintCount(const OptimizationSpec& spec) {
  int count = 0;
  for (const ThrowConstraint& c : kThrowConstraints) count += c.limit(spec) ? 1 : 0;
  return count;
}

}  // namespace boomerang

#endif  // BOOMERANG_OBJECTIVE_THROW_CONSTRAINTS_H_
