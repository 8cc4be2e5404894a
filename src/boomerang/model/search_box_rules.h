// The rules of the optimizer's search box, of the robust objective and of what may scatter, each
// worded once: the reader (problem_rules.cc, which adds where the keys were given),
// IsValidForOptimization, IsValidForDispersion and ThrowObjective all check them here, so that
// they cannot drift apart. Names are the
// problem file's keys (optimize.bounds.speed, objective.robust_samples). In the simulation layer
// because the reader, which has no optimizer, needs them too. Internal to the library.
#ifndef BOOMERANG_MODEL_SEARCH_BOX_RULES_H_
#define BOOMERANG_MODEL_SEARCH_BOX_RULES_H_

#include <optional>
#include <string>

#include "boomerang/model/problem.h"
#include "boomerang/options/dispersion_spec.h"

namespace boomerang::internal {

// The narrowest range a free parameter may have, as a fraction of max(1, |lower|, |upper|).
inline constexpr double kMinBoundsWidthFraction = 1e-6;

// The bounds of one free parameter, in any unit: false with why ("must have lower < upper, ...",
// to follow the key's name) unless both are finite, lower < upper, and upper - lower is at least
// kMinBoundsWidthFraction of their scale (a range of 5e-324 is none to search).
bool AreValidBounds(double lower, double upper, std::string* why);

// attitude_zxz gives the whole attitude at release: with it the layover, the spin phase and the
// pitch have no effect, so they can be neither free nor scattered.
bool IsReplacedByZxzAttitude(ThrowParameter parameter);

// What is wrong with a search box: the first parameter (in ThrowParameter order) whose bounds
// break AreValidBounds or that is free without effect (IsReplacedByZxzAttitude with
// attitude_zxz), and why, beginning with its key ("optimize.bounds.layover_deg has no effect
// ...").
struct SearchBoxViolation {
  ThrowParameter parameter = ThrowParameter::kSpeed;
  std::string key;  // "optimize.bounds.layover_deg"
  std::string message;
};
std::optional<SearchBoxViolation> CheckSearchBox(const Problem& problem);

// The layover and the pitch cannot scatter when attitude_zxz gives the attitude (it replaces
// them, IsReplacedByZxzAttitude): the first of them with a standard deviation > 0 then, by its
// key (dispersion.layover_sd_deg), and why, beginning with the key.
struct ScatterViolation {
  std::string key;
  std::string message;
};
std::optional<ScatterViolation> CheckScatterWithAttitude(const Problem& problem,
                                                         const DispersionSpec& spec);

// objective.robust_samples in [1, kMaxRobustSamples]; false with why, beginning with the key.
bool IsValidRobustSampleCount(int samples, std::string* why);

}  // namespace boomerang::internal

#endif  // BOOMERANG_MODEL_SEARCH_BOX_RULES_H_
