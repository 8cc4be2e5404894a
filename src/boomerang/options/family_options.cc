#include "boomerang/options/family_options.h"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "boomerang/core/enum_names.h"

namespace boomerang {
namespace {

constexpr internal::EnumNameTable<FamilyPreference, 4> kPreferenceNames = {{
    {FamilyPreference::kFirstFound, "first_found"},
    {FamilyPreference::kMostForgiving, "most_forgiving"},
    {FamilyPreference::kGentlestCatch, "gentlest_catch"},
    {FamilyPreference::kTypicalThrow, "typical_throw"},
}};

}  // namespace

std::string_view ToString(FamilyStage stage) {
  static constexpr internal::EnumNameTable<FamilyStage, 2> kStageNames = {{
      {FamilyStage::kTrace, "trace"},
      {FamilyStage::kMembers, "members"},
  }};
  return internal::NameOf(kStageNames, stage);
}

std::string_view ToString(FamilyPreference p) { return internal::NameOf(kPreferenceNames, p); }
bool StringToFamilyPreference(std::string_view name, FamilyPreference* p) {
  return internal::ValueOf(kPreferenceNames, name, p);
}
std::vector<std::string_view> FamilyPreferenceNames() {
  return internal::NamesOf(kPreferenceNames);
}

bool FamilyOptions::IsValid(std::string* error) const {
  const auto fail = [&](std::string why) {
    if (error != nullptr) *error = std::move(why);
    return false;
  };
  if (!(min_step > 0.0) || !(min_step <= initial_step) || !(initial_step <= max_step) ||
      !(max_step <= 1.0)) {
    return fail(fmt::format(
        "the family's steps must satisfy 0 < min_step <= step <= max_step <= 1 (box units; "
        "min_step {}, step {}, max_step {})",
        min_step, initial_step, max_step));
  }
  if (!(max_turn > 0.0) || !(max_turn <= DegreesToRadians(45.0))) {
    return fail(fmt::format("the family's max_turn must be in (0, 45] deg, not {} deg",
                            RadiansToDegrees(max_turn)));
  }
  if (max_members < 1 || max_members > 100'000) {
    return fail(
        fmt::format("the family's max_members must be in [1, 100000], not {}", max_members));
  }
  if (mesh_values < 1 || mesh_values > 20) {
    return fail(fmt::format("the family's mesh_values must be in [1, 20], not {}", mesh_values));
  }
  if (!(mesh_spacing > 0.0) || !(mesh_spacing <= 1.0)) {
    return fail(fmt::format("the family's mesh_spacing must be in (0, 1], not {}", mesh_spacing));
  }
  if (dispersion_samples < 0 || dispersion_samples > 100'000) {
    return fail(fmt::format("the family's dispersion_samples must be in [0, 100000], not {}",
                            dispersion_samples));
  }
  if (!(return_tolerance_m > 0.0) || !std::isfinite(return_tolerance_m)) {
    return fail(fmt::format("the family's return_tolerance_m must be positive and finite, not {}",
                            return_tolerance_m));
  }
  if (!(max_time_s > 0.0)) {
    return fail(fmt::format("the family's max_time_s must be positive (inf: no limit), not {}",
                            max_time_s));
  }
  if (num_threads < 1 || num_threads > 256) return fail("num_threads must be in [1, 256]");
  return true;
}

}  // namespace boomerang
