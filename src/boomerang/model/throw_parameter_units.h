// The one table of the throw parameters as files and reports name them: each parameter's key in
// [throw] and [optimize.bounds], the unit of that key (metres, m/s, degrees or rev/s) and how many
// SI units (m, m/s, rad, rad/s) one of it is. Keys, reports, CSV headers and per-unit
// sensitivities all read it, so that they cannot disagree.
#ifndef BOOMERANG_MODEL_THROW_PARAMETER_UNITS_H_
#define BOOMERANG_MODEL_THROW_PARAMETER_UNITS_H_

#include <array>
#include <string_view>

#include "boomerang/core/units.h"
#include "boomerang/model/problem.h"

namespace boomerang {

struct FileUnit {
  double si_per_unit = 1.0;
  std::string_view name;  // "m", "m/s", "deg", "rev/s"
};

struct ThrowParameterName {
  ThrowParameter parameter;
  std::string_view key;  // "release_height", "speed", "elevation_deg", ...
  FileUnit unit;
};

// In the order of ThrowParameter (and of ThrowVector).
inline constexpr std::array<ThrowParameterName, kThrowParameterCount> kThrowParameterNames = {{
    {ThrowParameter::kReleaseHeight, "release_height", {1.0, "m"}},
    {ThrowParameter::kSpeed, "speed", {1.0, "m/s"}},
    {ThrowParameter::kElevation, "elevation_deg", {DegreesToRadians(1.0), "deg"}},
    {ThrowParameter::kAzimuth, "azimuth_deg", {DegreesToRadians(1.0), "deg"}},
    {ThrowParameter::kLayover, "layover_deg", {DegreesToRadians(1.0), "deg"}},
    {ThrowParameter::kSpinRate, "spin_rev_per_s", {RevPerSecondToRadPerSecond(1.0), "rev/s"}},
    {ThrowParameter::kSpinPhase, "spin_phase_deg", {DegreesToRadians(1.0), "deg"}},
    {ThrowParameter::kPitch, "pitch_deg", {DegreesToRadians(1.0), "deg"}},
}};

constexpr const ThrowParameterName& NameOfThrowParameter(ThrowParameter parameter) {
  return kThrowParameterNames[static_cast<std::size_t>(parameter)];
}

constexpr FileUnit FileUnitOf(ThrowParameter parameter) {
  return NameOfThrowParameter(parameter).unit;
}

// The table is in ThrowParameter's order: its index is the parameter.
static_assert([] {
  for (std::size_t i = 0; i < kThrowParameterNames.size(); ++i) {
    if (static_cast<std::size_t>(kThrowParameterNames[i].parameter) != i) return false;
  }
  return true;
}());

}  // namespace boomerang

#endif  // BOOMERANG_MODEL_THROW_PARAMETER_UNITS_H_
