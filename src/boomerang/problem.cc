#include "boomerang/problem.h"

#include <cmath>

namespace boomerang {

Eigen::Vector3d Environment::MeanWindInertial() const {
  return -wind_speed * Eigen::Vector3d(std::cos(wind_from), std::sin(wind_from), 0.0);
}

Eigen::Vector3d Environment::WindVelocityInertial() const {
  return MeanWindInertial() + gust_inertial;
}

int OptimizationSpec::FreeParameterCount() const {
  int count = 0;
  for (const auto& b : bounds) count += b.has_value() ? 1 : 0;
  return count;
}

Eigen::Vector3d Problem::CatchPoint() const {
  return CatchPointFor(objective, throw_parameters.release_height);
}

std::string_view ToString(RobustMeasure measure) {
  return measure == RobustMeasure::kCatchProbability ? "catch_probability" : "mean_squared_miss";
}

}  // namespace boomerang
