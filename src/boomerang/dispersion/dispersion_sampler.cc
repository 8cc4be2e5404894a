#include "boomerang/dispersion/dispersion_sampler.h"

#include <cmath>
#include <random>

#include "boomerang/core/units.h"

namespace boomerang {
namespace {

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix, so distinct
// (seed, k) pairs give well separated Mersenne Twister seeds.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform in the open interval (0, 1) from the top 53 bits: never 0, so log() is finite.
double OpenUniform(std::mt19937_64& engine) {
  return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace

std::string_view ToString(ScatterSource source) {
  switch (source) {
    case ScatterSource::kReleaseHeight:
      return "release_height";
    case ScatterSource::kSpeed:
      return "speed";
    case ScatterSource::kElevation:
      return "elevation";
    case ScatterSource::kAzimuth:
      return "azimuth";
    case ScatterSource::kLayover:
      return "layover";
    case ScatterSource::kPitch:
      return "pitch";
    case ScatterSource::kSpinRate:
      return "spin";
    case ScatterSource::kWindSpeed:
      return "wind_speed";
    case ScatterSource::kWindDirection:
      return "wind_direction";
    case ScatterSource::kGustX:
      return "gust_x";
    case ScatterSource::kGustY:
      return "gust_y";
    case ScatterSource::kGustZ:
      return "gust_z";
  }
  return "unknown";
}

double StandardDeviation(const DispersionSpec& spec, ScatterSource source) {
  switch (source) {
    case ScatterSource::kReleaseHeight:
      return spec.release_height_sd;
    case ScatterSource::kSpeed:
      return spec.speed_sd;
    case ScatterSource::kElevation:
      return spec.elevation_sd;
    case ScatterSource::kAzimuth:
      return spec.azimuth_sd;
    case ScatterSource::kLayover:
      return spec.layover_sd;
    case ScatterSource::kPitch:
      return spec.pitch_sd;
    case ScatterSource::kSpinRate:
      return spec.spin_rate_sd;
    case ScatterSource::kWindSpeed:
      return spec.wind_speed_sd;
    case ScatterSource::kWindDirection:
      return spec.wind_direction_sd;
    case ScatterSource::kGustX:
    case ScatterSource::kGustY:
      return spec.gust_horizontal_sd;
    case ScatterSource::kGustZ:
      return spec.gust_vertical_sd;
  }
  return 0.0;
}

std::array<double, kScatterSourceCount> StandardNormalDraws(std::uint64_t seed, std::int64_t k) {
  std::mt19937_64 engine(Mix(Mix(seed) ^ static_cast<std::uint64_t>(k)));
  std::array<double, kScatterSourceCount> z{};
  static_assert(kScatterSourceCount % 2 == 0, "Box-Muller gives normals in pairs");
  for (int i = 0; i < kScatterSourceCount; i += 2) {
    // Box-Muller: two independent standard normals from two independent uniforms.
    const double radius = std::sqrt(-2.0 * std::log(OpenUniform(engine)));
    const double angle = 2.0 * kPi * OpenUniform(engine);
    z[i] = radius * std::cos(angle);
    z[i + 1] = radius * std::sin(angle);
  }
  return z;
}

ScatterDraw DrawScatter(const DispersionSpec& spec, std::uint64_t seed, std::int64_t k) {
  const std::array<double, kScatterSourceCount> z = StandardNormalDraws(seed, k);
  ScatterDraw draw;
  for (int i = 0; i < kScatterSourceCount; ++i) {
    draw.error[i] = StandardDeviation(spec, static_cast<ScatterSource>(i)) * z[i];
  }
  return draw;
}

ThrowVector<double> ThrowError(const ScatterDraw& draw) {
  ThrowVector<double> e{};
  e[static_cast<int>(ThrowParameter::kReleaseHeight)] = draw[ScatterSource::kReleaseHeight];
  e[static_cast<int>(ThrowParameter::kSpeed)] = draw[ScatterSource::kSpeed];
  e[static_cast<int>(ThrowParameter::kElevation)] = draw[ScatterSource::kElevation];
  e[static_cast<int>(ThrowParameter::kAzimuth)] = draw[ScatterSource::kAzimuth];
  e[static_cast<int>(ThrowParameter::kLayover)] = draw[ScatterSource::kLayover];
  e[static_cast<int>(ThrowParameter::kSpinRate)] = draw[ScatterSource::kSpinRate];
  e[static_cast<int>(ThrowParameter::kPitch)] = draw[ScatterSource::kPitch];
  return e;
}

Environment ScatteredEnvironment(const Environment& nominal, const ScatterDraw& draw) {
  Environment e = nominal;
  e.wind_speed += draw[ScatterSource::kWindSpeed];
  e.wind_from += draw[ScatterSource::kWindDirection];
  e.gust_inertial += Eigen::Vector3d(draw[ScatterSource::kGustX], draw[ScatterSource::kGustY],
                                     draw[ScatterSource::kGustZ]);
  return e;
}

Problem WithThrowError(const Problem& nominal, const ThrowVector<double>& error) {
  Problem p = nominal;
  p.objective.catch_point = nominal.CatchPoint();
  ThrowVector<double> t = ToThrowVector(nominal.throw_parameters);
  for (int i = 0; i < kThrowParameterCount; ++i) t[i] += error[i];
  SetFromThrowVector(t, &p.throw_parameters);
  return p;
}

Problem ScatteredProblem(const Problem& nominal, const ScatterDraw& draw) {
  Problem p = WithThrowError(nominal, ThrowError(draw));
  p.environment = ScatteredEnvironment(nominal.environment, draw);
  return p;
}

std::uint64_t RobustSampleSeed(std::uint64_t seed) { return Mix(seed ^ 0x526f627573742121ULL); }

}  // namespace boomerang
