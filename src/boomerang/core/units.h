// Unit conversions at the edges of the library. Inside, everything is SI and radians; degrees
// and revolutions per second appear only in problem files and reports.
#ifndef BOOMERANG_CORE_UNITS_H_
#define BOOMERANG_CORE_UNITS_H_

#include <numbers>

namespace boomerang {

inline constexpr double kPi = std::numbers::pi;

constexpr double DegreesToRadians(double degrees) { return degrees * (kPi / 180.0); }
constexpr double RadiansToDegrees(double radians) { return radians * (180.0 / kPi); }
constexpr double RevPerSecondToRadPerSecond(double rev_per_s) { return rev_per_s * 2.0 * kPi; }
constexpr double RadPerSecondToRevPerSecond(double rad_per_s) { return rad_per_s / (2.0 * kPi); }

}  // namespace boomerang

#endif  // BOOMERANG_CORE_UNITS_H_
