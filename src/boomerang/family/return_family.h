// The family of exact returns (docs/optimizer.md, "The family of returns"). At a closest
// approach the miss is perpendicular to the velocity, so an exact return is two conditions: the
// two components of the miss P(t*) - C in the plane normal to the return velocity V(t*). With
// three free parameters the returning throws form a curve; TraceReturnFamily follows it by
// pseudo-arclength continuation (curve_continuation.h) in the box of [optimize.bounds], each
// member corrected by Newton's method with the Jacobian of the flight by automatic
// differentiation, until it leaves the bounds, breaks a constraint, stops being a closest
// approach (it lands first), or the step control fails. With four or more free parameters the
// family is a surface or more: it is sampled by curves of the three traced parameters
// (TracedParameters) through the start, and through a mesh of values of the others
// (FamilyOptions::mesh_values), each started by the local stage (Levenberg-Marquardt) from the
// start with the held parameters moved.
#ifndef BOOMERANG_FAMILY_RETURN_FAMILY_H_
#define BOOMERANG_FAMILY_RETURN_FAMILY_H_

#include <string>
#include <vector>

#include "boomerang/family/family_summary.h"
#include "boomerang/model/problem.h"
#include "boomerang/options/dispersion_spec.h"
#include "boomerang/options/family_options.h"

namespace boomerang {

// Why a problem's family cannot be traced: IsValidForOptimization fails for its nominal problem
// (the family lives in the same box, under the same constraints), or
// IsValidForDispersion(problem, dispersion) does.
bool IsValidForFamily(const Problem& problem, const DispersionSpec& dispersion, std::string* error);

// Calm air (no wind) and the catch point on the vertical through the release point: a rotation
// of a returning throw about the vertical is another returning throw.
bool AzimuthIsSymmetry(const Problem& problem);

// The (at most three) free parameters a curve traces, in this order of preference: azimuth,
// layover, elevation, speed, spin, release height, pitch, spin phase; with AzimuthIsSymmetry the
// azimuth comes last.
std::vector<ThrowParameter> TracedParameters(const Problem& problem);

// Traces the family through problem.throw_parameters (clamped into the bounds), which should
// return within options.return_tolerance_m (run Optimize first, or start from a [throw] that
// returns: the start is corrected onto the family by Newton's method, and kNoStart is the answer
// when that fails). problem.objective.robust is ignored: the members return when thrown exactly.
// With fewer than three free parameters the returns are isolated: the family is the corrected start
// alone. Each member's forgiveness: its linearised sensitivities (central differences of its
// return point, miss_sensitivities.h) and, when `dispersion` has scatter and
// options.dispersion_samples > 0, its catch probability under that scatter (the file's
// [dispersion]; the default scatters nothing).
// Preconditions: IsValidForFamily(problem, dispersion) and options.IsValid(); throws
// std::invalid_argument with the reason otherwise.
ReturnFamilySummary TraceReturnFamily(const Problem& problem, const FamilyOptions& options,
                                      const DispersionSpec& dispersion = {});

}  // namespace boomerang

#endif  // BOOMERANG_FAMILY_RETURN_FAMILY_H_
