#include "boomerang/family/family_summary.h"

#include <fmt/format.h>

#include "boomerang/core/enum_names.h"
#include "boomerang/model/throw_parameter_units.h"
#include "boomerang/model/throw_state.h"

namespace boomerang {
namespace {

constexpr internal::EnumNameTable<FamilyTermination, 6> kFamilyTerminationNames = {{
    {FamilyTermination::kTraced, "traced"},
    {FamilyTermination::kMaxMembers, "max_members"},
    {FamilyTermination::kNoStart, "no_start"},
    {FamilyTermination::kTimeLimit, "time_limit"},
    {FamilyTermination::kInterrupted, "interrupted"},
    {FamilyTermination::kForcedStop, "forced_stop"},
}};

constexpr internal::EnumNameTable<FamilyEndKind, 7> kFamilyEndKindNames = {{
    {FamilyEndKind::kBound, "bound"},
    {FamilyEndKind::kConstraint, "constraint"},
    {FamilyEndKind::kReturnKind, "return_kind"},
    {FamilyEndKind::kStepControl, "step_control"},
    {FamilyEndKind::kClosedLoop, "closed_loop"},
    {FamilyEndKind::kMaxMembers, "max_members"},
    {FamilyEndKind::kStopped, "stopped"},
}};

// "azimuth_deg 41.2, layover_deg 75.3, elevation_deg 20.1": the given parameters of t.
std::string Values(const std::vector<ThrowParameter>& parameters, const ThrowParameters& t) {
  const ThrowVector<double> v = ToThrowVector(t);
  std::string s;
  for (ThrowParameter p : parameters) {
    s += fmt::format("{}{} {:.4g}", s.empty() ? "" : ", ", ThrowParameterKey(p),
                     v[static_cast<int>(p)] / FileUnitOf(p).si_per_unit);
  }
  return s;
}

}  // namespace

std::string_view ToString(FamilyTermination type) {
  return internal::NameOf(kFamilyTerminationNames, type);
}

std::string_view ToString(FamilyEndKind kind) {
  return internal::NameOf(kFamilyEndKindNames, kind);
}

std::string ReturnFamilySummary::BriefReport() const {
  return fmt::format(
      "boomerang family: {}, {} members on {} curve{} after {} + {} Jacobian flights in "
      "{:.2f} s",
      ToString(termination_type), members.size(), curves.size(), curves.size() == 1 ? "" : "s",
      flights, jacobian_flights, wall_time_s);
}

std::string ReturnFamilySummary::FullReport() const {
  std::string s = "Boomerang family report\n";
  s += fmt::format("  termination        {} ({})\n", ToString(termination_type), message);
  for (size_t c = 0; c < curves.size(); ++c) {
    const FamilyCurve& curve = curves[c];
    s += fmt::format("Curve {}: {} members, traced in ", c, curve.member_count);
    for (size_t k = 0; k < curve.traced.size(); ++k) {
      s += fmt::format("{}{}", k == 0 ? "" : ", ", ThrowParameterKey(curve.traced[k]));
    }
    for (const auto& [parameter, value] : curve.held) {
      s += fmt::format("; {} held at {:.4g}", ThrowParameterKey(parameter),
                       value / FileUnitOf(parameter).si_per_unit);
    }
    s += "\n";
    if (curve.member_count == 0) continue;
    const ReturnFamilyMember& first = members[curve.first_member];
    const ReturnFamilyMember& last = members[curve.first_member + curve.member_count - 1];
    s += fmt::format("  from  {} ({})\n", Values(curve.traced, first.throw_parameters),
                     curve.ends[0].description);
    s += fmt::format("  to    {} ({})\n", Values(curve.traced, last.throw_parameters),
                     curve.ends[1].description);
  }
  for (const FamilyTurningPoint& t : turning_points) {
    s += fmt::format("Turning point (curve {}, after member {}): {} reaches a {} at {}\n", t.curve,
                     t.after_member, ThrowParameterKey(t.parameter),
                     t.maximum ? "maximum" : "minimum", Values({t.parameter}, t.throw_parameters));
  }
  for (const FamilyBranchPoint& b : branch_points) {
    s += fmt::format(
        "Branch point (curve {}, after member {}): another branch of returns crosses near {} "
        "(smallest singular value {:.3g} m)\n",
        b.curve, b.after_member, Values(free_parameters, b.throw_parameters),
        b.smallest_singular_value);
  }
  for (const std::string& note : notes) s += "Note: " + note + "\n";
  s += fmt::format(
      "Cost: {} flights, {} with their Jacobian, {} for the members, {} for their "
      "sensitivities; {:.3f} s\n",
      flights, jacobian_flights, member_flights, sensitivity_flights, wall_time_s);
  return s;
}

}  // namespace boomerang
