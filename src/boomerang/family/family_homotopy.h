// The start of a mesh curve, reached from the start's curve by homotopy in the held values.
// Internal to the tracer.
#ifndef BOOMERANG_FAMILY_FAMILY_HOMOTOPY_H_
#define BOOMERANG_FAMILY_FAMILY_HOMOTOPY_H_

#include <vector>

#include "boomerang/core/curve_continuation.h"
#include "boomerang/family/family_limits.h"
#include "boomerang/family/family_plan.h"
#include "boomerang/family/return_conditions.h"
#include "boomerang/model/problem.h"
#include "boomerang/options/family_options.h"

namespace boomerang::internal {

// A mesh curve's start, by homotopy from the start point (on the curve of the start's held
// values): the held values move towards the plan's in steps of at most max_step of their bounds,
// and after each step the point is corrected onto the new curve by minimum-norm Newton; a step
// that fails is halved, down to min_step. Local polishing from the start with the held values
// moved at once fails for moves of a third of the bounds (it lands where the gradient vanishes
// far from any return). The homotopy's end may lie outside the box or break a constraint: the
// local stage then polishes it from the nearest point of the box.
bool StartMeshCurve(const Problem& problem, const ThrowParameters& start,
                    const std::vector<ThrowParameter>& traced, const Held& from_held,
                    const Held& to_held, const CurvePoint& from_point,
                    const ReturnConditions& target, const FamilyOptions& options,
                    const FamilyLimits& limits, CurvePoint* point, long* evaluations);

}  // namespace boomerang::internal

#endif  // BOOMERANG_FAMILY_FAMILY_HOMOTOPY_H_
