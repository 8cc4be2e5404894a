// A throw flown only as far as its return point (model.md §8), and the shift of that point
// between two throws of a problem: the central differences that the dispersion's ranking of the
// sources of scatter (dispersion.h, ScatterSensitivity) and the family's forgiveness
// (miss_sensitivities.h) are made of.
#ifndef BOOMERANG_FLIGHT_RETURN_POINT_SHIFT_H_
#define BOOMERANG_FLIGHT_RETURN_POINT_SHIFT_H_

#include <Eigen/Core>

#include "boomerang/core/stop_condition.h"
#include "boomerang/flight/flight_result.h"
#include "boomerang/flight/flight_run_options.h"
#include "boomerang/model/problem.h"

namespace boomerang {

// Only the return point matters: stop there, record nothing. The return point is the one the
// whole flight has (the steps up to it are the same).
FlightRunOptions ReturnPointOnly(const StopCondition& stop);

struct ReturnPointShift {
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // P(plus) - P(minus) [m], inertial
  // How each throw's return point was found (model.md §8).
  ReturnKind plus_kind = ReturnKind::kEndedFirst;
  ReturnKind minus_kind = ReturnKind::kEndedFirst;
  // Both flights ended for a physical reason (FlightResult::IsPhysical); false when the numerics
  // or the stop condition cut one short.
  bool physical = false;
  // One of them was cut short by the stop condition (a deadline or an interrupt): not a property
  // of the throws, and flying again later could give the shift.
  bool stopped = false;

  // A difference of like points: both flights physical and both return points of the same kind,
  // a closest approach or a landing point (not the last state of a flight that ended before
  // either). A closest approach on one side and a landing on the other is continuous in the
  // throw but not smooth, so their difference is no central difference of one smooth function.
  bool IsComparable() const {
    return physical && plus_kind == minus_kind && plus_kind != ReturnKind::kEndedFirst;
  }
};

// Flies `plus` and `minus` (in that order) with ReturnPointOnly(stop). Precondition: IsValid for
// both (simulation.h); throws std::invalid_argument otherwise.
ReturnPointShift FlyReturnPointShift(const Problem& plus, const Problem& minus,
                                     const StopCondition& stop);

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_RETURN_POINT_SHIFT_H_
