#include "boomerang/model/search_box_rules.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "boomerang/model/throw_state.h"

namespace boomerang::internal {

bool AreValidBounds(double lower, double upper, std::string* why) {
  if (!(std::isfinite(lower) && std::isfinite(upper) && lower < upper)) {
    if (why != nullptr) {
      *why =
          "must have lower < upper, both finite (to keep a parameter fixed, leave it out of "
          "[optimize.bounds])";
    }
    return false;
  }
  // The search works in the box scaled to [0, 1]: a range narrower than a millionth of its
  // scale divides by next to nothing (5e-324 by zero's neighbour) and is no range to search.
  const double scale = std::max({1.0, std::abs(lower), std::abs(upper)});
  if (upper - lower >= kMinBoundsWidthFraction * scale) return true;
  if (why != nullptr) {
    *why = fmt::format(
        "is {:.3g} wide, narrower than the search can resolve (at least {:g} times the largest of "
        "1, |lower| and |upper|); to keep a parameter fixed, leave it out of [optimize.bounds]",
        upper - lower, kMinBoundsWidthFraction);
  }
  return false;
}

bool IsReplacedByZxzAttitude(ThrowParameter parameter) {
  return parameter == ThrowParameter::kLayover || parameter == ThrowParameter::kSpinPhase ||
         parameter == ThrowParameter::kPitch;
}

std::optional<SearchBoxViolation> CheckSearchBox(const Problem& problem) {
  const bool zxz = problem.throw_parameters.attitude_zxz.has_value();
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto& b = problem.optimization.bounds[i];
    if (!b) continue;
    const auto parameter = static_cast<ThrowParameter>(i);
    const std::string key = fmt::format("optimize.bounds.{}", ThrowParameterKey(parameter));
    if (std::string why; !AreValidBounds(b->lower, b->upper, &why)) {
      return SearchBoxViolation{parameter, key, key + " " + why};
    }
    if (zxz && IsReplacedByZxzAttitude(parameter)) {
      return SearchBoxViolation{
          parameter, key,
          key +
              " has no effect when the attitude is given by attitude_zxz, so it cannot be "
              "free; give the attitude by layover_deg, spin_phase_deg and pitch_deg to "
              "optimize it"};
    }
  }
  return std::nullopt;
}

std::optional<ScatterViolation> CheckScatterWithAttitude(const Problem& problem,
                                                         const DispersionSpec& spec) {
  if (!problem.throw_parameters.attitude_zxz) return std::nullopt;
  const struct {
    const char* key;
    const char* angle;
    double sd;
  } scatters[] = {{"dispersion.layover_sd_deg", "layover", spec.layover_sd},
                  {"dispersion.pitch_sd_deg", "pitch", spec.pitch_sd}};
  for (const auto& s : scatters) {
    if (s.sd > 0.0) {
      return ScatterViolation{
          s.key,
          fmt::format("{} must be 0: with attitude_zxz the {} has no effect, so it cannot "
                      "scatter; give the attitude by layover_deg and pitch_deg to scatter it",
                      s.key, s.angle)};
    }
  }
  return std::nullopt;
}

bool IsValidRobustSampleCount(int samples, std::string* why) {
  if (samples >= 1 && samples <= kMaxRobustSamples) return true;
  if (why != nullptr) {
    *why =
        fmt::format("objective.robust_samples = {} must be in [1, {}]", samples, kMaxRobustSamples);
  }
  return false;
}

}  // namespace boomerang::internal
