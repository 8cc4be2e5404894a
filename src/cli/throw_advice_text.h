// The optimizer's answer in words a thrower can use: which way to throw relative to the wind,
// how much layover, how high, how hard, how much spin, and what the flight will look like.
#ifndef BOOMERANG_CLI_THROW_ADVICE_TEXT_H_
#define BOOMERANG_CLI_THROW_ADVICE_TEXT_H_

#include <string>

#include "boomerang/search/optimization_summary.h"

namespace boomerang::cli {

// The azimuth of the throw relative to the direction the wind comes from, in degrees, in
// (-180, 180]: positive to the left of the wind, negative to the right (azimuths grow from X
// towards Y, i.e. to the left).
double DegreesLeftOfTheWind(double azimuth, double wind_from);

std::string ThrowAdviceText(const OptimizationSummary& summary);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_THROW_ADVICE_TEXT_H_
