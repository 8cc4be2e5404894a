// The Monte Carlo draws of a dispersion (model: independent Gaussian errors on the throw and the
// wind). Sample k's errors depend only on (seed, k): its own std::mt19937_64 (whose output the
// C++ standard fixes bit for bit) is seeded by a SplitMix64 hash of the pair, and its uniforms go
// through our own Box-Muller transform (std::normal_distribution is implementation-defined). So
// a sample is the same on any number of threads, in any order, and whatever the sample count.
#ifndef BOOMERANG_DISPERSION_DISPERSION_SAMPLER_H_
#define BOOMERANG_DISPERSION_DISPERSION_SAMPLER_H_

#include <array>
#include <cstdint>
#include <string_view>

#include "boomerang/model/problem.h"
#include "boomerang/model/throw_state.h"
#include "boomerang/options/dispersion_spec.h"

namespace boomerang {

// What scatters. Every sample draws one standard normal for each, whether its standard
// deviation is zero or not, so switching one source on leaves the others' draws unchanged.
enum class ScatterSource {
  kReleaseHeight,
  kSpeed,
  kElevation,
  kAzimuth,
  kLayover,
  kPitch,
  kSpinRate,
  kWindSpeed,
  kWindDirection,
  kGustX,
  kGustY,
  kGustZ,
};
inline constexpr int kScatterSourceCount = 12;

// A short name for reports ("speed", "wind_direction", "gust_x", ...).
std::string_view ToString(ScatterSource source);
// The source's standard deviation in the spec (SI units and radians).
double StandardDeviation(const DispersionSpec& spec, ScatterSource source);

// Sample k's standard normal draws, one per ScatterSource.
std::array<double, kScatterSourceCount> StandardNormalDraws(std::uint64_t seed, std::int64_t k);

// One sample's errors in SI units and radians: standard deviation x standard normal.
struct ScatterDraw {
  std::array<double, kScatterSourceCount> error{};
  double& operator[](ScatterSource s) { return error[static_cast<int>(s)]; }
  double operator[](ScatterSource s) const { return error[static_cast<int>(s)]; }
};
ScatterDraw DrawScatter(const DispersionSpec& spec, std::uint64_t seed, std::int64_t k);

// The throw parameters' part of a draw, indexed like ThrowVector (spin phase does not scatter).
ThrowVector<double> ThrowError(const ScatterDraw& draw);
// The environment of one throw: wind speed and direction moved, the gust added.
Environment ScatteredEnvironment(const Environment& nominal, const ScatterDraw& draw);
// The nominal problem with `error` (SI units, radians) added to its throw. The catch point stays
// where the nominal problem has it (the hand that catches does not move with the release height's
// error).
Problem WithThrowError(const Problem& nominal, const ThrowVector<double>& error);
// The nominal problem with one sample's throw (WithThrowError) and air.
Problem ScatteredProblem(const Problem& nominal, const ScatterDraw& draw);

// The seed of the robust optimizer's common random samples: a stream of its own, so that the
// larger evaluation set (seed itself) does not contain the samples the throw was fitted to.
std::uint64_t RobustSampleSeed(std::uint64_t seed);

}  // namespace boomerang

#endif  // BOOMERANG_DISPERSION_DISPERSION_SAMPLER_H_
