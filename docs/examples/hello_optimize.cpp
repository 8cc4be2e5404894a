// hello_optimize: the smallest complete use of the boomerang library. It describes the paper's
// two-wing boomerang in calm air, frees three throw parameters, asks the optimizer for a throw
// that comes back to the hand, and prints the answer.
//
// Build it against an installed boomerang with CMake:
//   find_package(boomerang REQUIRED)
//   target_link_libraries(hello_optimize PRIVATE boomerang::boomerang)
#include <boomerang/core/units.h>
#include <boomerang/search/optimizer.h>

#include <iostream>

int main() {
  using namespace boomerang;

  Problem problem;  // the defaults are the paper's boomerang and air (model.md §3, §4)
  problem.name = "hello";
  problem.throw_parameters.speed = 25.0;                        // m/s
  problem.throw_parameters.elevation = DegreesToRadians(10.0);  // SI and radians inside
  problem.throw_parameters.layover = DegreesToRadians(60.0);
  problem.throw_parameters.spin_rate = RevPerSecondToRadPerSecond(10.0);

  // Free the speed, the elevation and the layover within bounds; everything else stays fixed.
  auto bound = [&](ThrowParameter p, double lower, double upper) {
    problem.optimization.bounds[static_cast<int>(p)] = ParameterBounds{lower, upper};
  };
  bound(ThrowParameter::kSpeed, 10.0, 35.0);
  bound(ThrowParameter::kElevation, 0.0, DegreesToRadians(40.0));
  bound(ThrowParameter::kLayover, 0.0, DegreesToRadians(90.0));
  problem.optimization.min_range = 10.0;  // it must fly at least 10 m out

  OptimizerOptions options;  // GN_DIRECT_L, then Ceres; documented defaults
  options.max_evaluations = 800;
  // A nominal problem (neither objective.robust nor objective.prefer): no scatter and no family
  // settings to give, so the defaults.
  const DispersionSpec no_scatter;
  const FamilyOptions no_family;
  std::string error;
  if (!IsValidForOptimization(problem, no_scatter, no_family, &error) || !options.IsValid(&error)) {
    std::cerr << "invalid problem: " << error << "\n";
    return 2;
  }

  const OptimizationSummary summary = Optimize(problem, options);
  std::cout << summary.BriefReport() << "\n";
  std::cout << summary.FullReport();
  return summary.IsConverged() ? 0 : 1;
}
