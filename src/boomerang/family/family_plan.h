// Which curves sample the family (docs/family.md): the traced parameters' curve through the
// start, and one through each point of a mesh of the other free parameters' values around the
// start's. TracedParameters and AzimuthIsSymmetry (return_family.h) are defined with them, in
// family_plan.cc. Internal to the tracer.
#ifndef BOOMERANG_FAMILY_FAMILY_PLAN_H_
#define BOOMERANG_FAMILY_FAMILY_PLAN_H_

#include <utility>
#include <vector>

#include "boomerang/model/problem.h"

namespace boomerang::internal {

// The held parameters of one curve and their values.
using Held = std::vector<std::pair<ThrowParameter, double>>;

// The problem of one curve: the traced parameters free, the held ones at their values in its
// [throw], exact throws only.
Problem CurveProblem(const Problem& base, const ThrowParameters& start,
                     const std::vector<ThrowParameter>& traced, const Held& held);

// The held values of every curve: the start's first, then the mesh around them, mesh_spacing of
// each meshed parameter's bounds apart (the symmetric azimuth stays at the start's); values
// outside the bounds are left out.
std::vector<Held> CurvePlans(const Problem& problem, const ThrowParameters& start,
                             const std::vector<ThrowParameter>& traced, int mesh_values,
                             double mesh_spacing, bool symmetric);

}  // namespace boomerang::internal

#endif  // BOOMERANG_FAMILY_FAMILY_PLAN_H_
