// One curve of the family traced both ways from a point on it (core/curve_continuation.h on the
// return conditions, return_conditions.h), and put as the summary's members, turning and branch
// points, with each end in words. Internal to the tracer.
#ifndef BOOMERANG_FAMILY_FAMILY_CURVE_H_
#define BOOMERANG_FAMILY_FAMILY_CURVE_H_

#include <atomic>
#include <vector>

#include "boomerang/core/curve_continuation.h"
#include "boomerang/core/stop_condition.h"
#include "boomerang/family/family_limits.h"
#include "boomerang/family/family_plan.h"
#include "boomerang/family/family_summary.h"
#include "boomerang/family/return_conditions.h"
#include "boomerang/options/family_options.h"

namespace boomerang::internal {

// The continuation's settings from the family's.
internal::ContinuationOptions ContinuationOptionsOf(const FamilyOptions& o);

// How one traced curve ended and what it holds.
struct TracedCurve {
  FamilyCurve curve;
  std::vector<ReturnFamilyMember> members;         // their flights and forgiveness come later
  std::vector<FamilyTurningPoint> turning_points;  // after_member counted within the curve
  std::vector<FamilyBranchPoint> branch_points;
  long flights = 0, jacobian_flights = 0;
  bool reached_max_points = false;
  StopReason stopped_by = StopReason::kNone;
};

// Both directions from the start point, merged into one curve in order: the backward trace
// reversed, then the forward one.
TracedCurve TraceBothWays(const ReturnConditions& conditions, const CurvePoint& start,
                          const std::vector<ThrowParameter>& traced, const Held& held,
                          int max_points_per_direction, const FamilyOptions& options,
                          const FamilyLimits& limits, FamilyReporter& reporter,
                          std::atomic<long>& traced_so_far, int curve_index);

}  // namespace boomerang::internal

#endif  // BOOMERANG_FAMILY_FAMILY_CURVE_H_
