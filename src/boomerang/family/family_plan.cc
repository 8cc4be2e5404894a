#include "boomerang/family/family_plan.h"

#include <algorithm>

#include "boomerang/family/return_family.h"
#include "boomerang/model/throw_state.h"

namespace boomerang {

bool AzimuthIsSymmetry(const Problem& problem) {
  const Eigen::Vector3d c = problem.CatchPoint();
  return problem.environment.wind_speed == 0.0 &&
         problem.environment.gust_inertial.head<2>().isZero() && c(0) == 0.0 && c(1) == 0.0;
}

std::vector<ThrowParameter> TracedParameters(const Problem& problem) {
  std::vector<ThrowParameter> order = {ThrowParameter::kAzimuth,   ThrowParameter::kLayover,
                                       ThrowParameter::kElevation, ThrowParameter::kSpeed,
                                       ThrowParameter::kSpinRate,  ThrowParameter::kReleaseHeight,
                                       ThrowParameter::kPitch,     ThrowParameter::kSpinPhase};
  if (AzimuthIsSymmetry(problem)) std::rotate(order.begin(), order.begin() + 1, order.end());
  std::vector<ThrowParameter> traced;
  for (ThrowParameter p : order) {
    if (problem.optimization.bounds[static_cast<int>(p)] && traced.size() < 3) traced.push_back(p);
  }
  // In ThrowParameter order, as the objective lists its free parameters.
  std::sort(traced.begin(), traced.end());
  return traced;
}

namespace internal {

Problem CurveProblem(const Problem& base, const ThrowParameters& start,
                     const std::vector<ThrowParameter>& traced, const Held& held) {
  Problem p = base;
  p.objective.robust = false;
  ThrowVector<double> v = ToThrowVector(start);
  for (const auto& [parameter, value] : held) v[static_cast<int>(parameter)] = value;
  SetFromThrowVector(v, &p.throw_parameters);
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto parameter = static_cast<ThrowParameter>(i);
    if (std::find(traced.begin(), traced.end(), parameter) == traced.end()) {
      p.optimization.bounds[i].reset();
    }
  }
  return p;
}

std::vector<Held> CurvePlans(const Problem& problem, const ThrowParameters& start,
                             const std::vector<ThrowParameter>& traced, int mesh_values,
                             double mesh_spacing, bool symmetric) {
  const ThrowVector<double> v = ToThrowVector(start);
  Held at_start;
  std::vector<int> meshed;  // indices into at_start
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto p = static_cast<ThrowParameter>(i);
    if (!problem.optimization.bounds[i] ||
        std::find(traced.begin(), traced.end(), p) != traced.end()) {
      continue;
    }
    if (!(symmetric && p == ThrowParameter::kAzimuth)) {
      meshed.push_back(static_cast<int>(at_start.size()));
    }
    at_start.push_back({p, v[i]});
  }
  std::vector<Held> plans = {at_start};
  long combinations = 1;
  for (size_t k = 0; k < meshed.size(); ++k) combinations *= mesh_values;
  for (long c = 0; c < combinations; ++c) {
    Held held = at_start;
    long rest = c;
    bool inside = true, moved = false;
    for (const int k : meshed) {
      const ParameterBounds& b = *problem.optimization.bounds[static_cast<int>(held[k].first)];
      const long j = rest % mesh_values - (mesh_values - 1) / 2;
      rest /= mesh_values;
      held[k].second += static_cast<double>(j) * mesh_spacing * (b.upper - b.lower);
      inside = inside && held[k].second >= b.lower && held[k].second <= b.upper;
      moved = moved || j != 0;
    }
    if (inside && moved) plans.push_back(std::move(held));
  }
  return plans;
}

}  // namespace internal
}  // namespace boomerang
