#include "boomerang/options/dispersion_spec.h"

#include <fmt/format.h>

#include <cmath>
#include <string_view>
#include <utility>

namespace boomerang {

bool DispersionSpec::HasScatter() const {
  for (double sd :
       {release_height_sd, speed_sd, elevation_sd, azimuth_sd, layover_sd, pitch_sd, spin_rate_sd,
        wind_speed_sd, wind_direction_sd, gust_horizontal_sd, gust_vertical_sd}) {
    if (sd > 0.0) return true;
  }
  return false;
}

bool DispersionSpec::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  const std::pair<std::string_view, double> deviations[] = {
      {"release_height_sd", release_height_sd},
      {"speed_sd", speed_sd},
      {"elevation_sd", elevation_sd},
      {"azimuth_sd", azimuth_sd},
      {"layover_sd", layover_sd},
      {"pitch_sd", pitch_sd},
      {"spin_rate_sd", spin_rate_sd},
      {"wind_speed_sd", wind_speed_sd},
      {"wind_direction_sd", wind_direction_sd},
      {"gust_horizontal_sd", gust_horizontal_sd},
      {"gust_vertical_sd", gust_vertical_sd},
  };
  for (const auto& [name, sd] : deviations) {
    if (!std::isfinite(sd) || sd < 0.0) {
      return fail(fmt::format("dispersion {} = {} must be finite and >= 0", name, sd));
    }
  }
  if (samples < 1 || samples > kMaxDispersionSamples) {
    return fail(
        fmt::format("dispersion samples = {} must be in [1, {}]", samples, kMaxDispersionSamples));
  }
  if (!std::isfinite(catch_radius) || !(catch_radius > 0.0)) {
    return fail(fmt::format("dispersion catch_radius = {} m must be finite and > 0", catch_radius));
  }
  if (integrator_tolerance && !IsValidIntegratorTolerance(*integrator_tolerance)) {
    return fail(fmt::format("dispersion integrator_tolerance = {} must be in [{}, {}]",
                            *integrator_tolerance, kMinIntegratorTolerance,
                            kMaxIntegratorTolerance));
  }
  return true;
}

}  // namespace boomerang
