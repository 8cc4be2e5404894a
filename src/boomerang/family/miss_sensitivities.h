// A family member's forgiveness to first order (family_summary.h, MemberForgiveness): the change
// of its miss with each free parameter, per unit of the parameter's file key, by central
// differences of the return point flown at the problem's own [simulation] settings.
#ifndef BOOMERANG_FAMILY_MISS_SENSITIVITIES_H_
#define BOOMERANG_FAMILY_MISS_SENSITIVITIES_H_

#include <Eigen/Core>
#include <vector>

#include "boomerang/core/stop_condition.h"
#include "boomerang/family/family_summary.h"
#include "boomerang/model/problem.h"

namespace boomerang::internal {

// The central differences' step in `parameter`: a tenth of its file unit (0.1 m, 0.1 m/s,
// 0.1 deg, 0.1 rev/s), in SI units and radians.
double SensitivityStep(ThrowParameter parameter);

// The problem with one parameter of its throw moved by `delta` (SI units, radians), the catch
// point kept where the problem has it: as for the dispersion's scattered throws, the hand that
// catches does not move with the thrower's error in the release height.
//
// A member on a bound of [optimize.bounds] is moved outside it: the bounds are the throwers'
// rules, not limits of the physics, and a flight is valid for any finite throw (simulation.h), so
// the difference stays central (error O(h^2)) where a one-sided one inside the box would be O(h),
// and that at the curves' ends, where the members sit on the bounds. A throw moved below the
// ground is a flight that fails (kReleasedBelowGround), handled as any failure.
Problem MovedThrow(const Problem& problem, ThrowParameter parameter, double delta);

struct MissSensitivities {
  // One per free parameter of the problem ([optimize.bounds]), in ThrowParameter order.
  std::vector<MissSensitivity> sensitivities;
  // sqrt(sum of horizontal_miss_per_unit^2) [m]; NaN when not known.
  double linearized_miss = 0.0;
  // False when a column could not be had: a flight of it was cut short by `stop` (a deadline or
  // an interrupt), or it fell back on the Jet Jacobian and that flight failed too. Its entries
  // are then NaN, and so is linearized_miss.
  bool known = true;
  long flights = 0;           // two per free parameter (double)
  long jacobian_flights = 0;  // 1 when a column fell back on the Jet Jacobian, else 0
};

// At problem.throw_parameters, a member whose own flight came back with the velocity
// `return_velocity` (V(t*)): for each free parameter (P(+h) - P(-h)) / 2h of MovedThrow's throws
// flown to their return points under `stop`, h = SensitivityStep, onto the plane normal to V,
// per file unit. A column whose two flights do not come back alike (ReturnPointShift::IsComparable:
// one failed, or one lands first and the other comes back) is the Jet Jacobian's instead; one cut
// short by `stop` is unknown (MissSensitivities::known). The parameters' flights run on up to
// `num_threads` threads; the result does not depend on it.
MissSensitivities ComputeMissSensitivities(const Problem& problem,
                                           const Eigen::Vector3d& return_velocity,
                                           const StopCondition& stop, int num_threads);

}  // namespace boomerang::internal

#endif  // BOOMERANG_FAMILY_MISS_SENSITIVITIES_H_
