// A throw flown only as far as its return point (model.md §8), and the shift of that point
// between two throws of a problem: the central differences that the dispersion's ranking of the
// sources of scatter (dispersion.h, ScatterSensitivity) and the family's forgiveness
// (miss_sensitivities.h) are made of.
#ifndef BOOMERANG_FLIGHT_RETURN_POINT_SHIFT_H_
#define BOOMERANG_FLIGHT_RETURN_POINT_SHIFT_H_

#include <Eigen/Core>

#include "boomerang/core/stop_condition.h"
#include "boomerang/flight/flight_run_options.h"
#include "boomerang/model/problem.h"

namespace boomerang {

// Only the return point matters: stop there, record nothing. The return point is the one the
// whole flight has (the steps up to it are the same).
FlightRunOptions ReturnPointOnly(const StopCondition& stop);

struct ReturnPointShift {
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // P(plus) - P(minus) [m], inertial
  // Both flights ended for a physical reason (FlightResult::IsPhysical): a throw that lands
  // before it comes back counts, its landing point standing in for the return point (model.md
  // §8), as does one still flying at the time limit (its last state); one that the numerics or
  // the stop condition cut short does not, and its shift means nothing.
  bool physical = false;
};

// Flies `plus` and `minus` (in that order) with ReturnPointOnly(stop). Precondition: IsValid for
// both (simulation.h); throws std::invalid_argument otherwise.
ReturnPointShift FlyReturnPointShift(const Problem& plus, const Problem& minus,
                                     const StopCondition& stop);

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_RETURN_POINT_SHIFT_H_
