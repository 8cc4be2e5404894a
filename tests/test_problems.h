// Problems shared by the tests, built in code (not read from problems/, so that editing a
// shipped file cannot change what a physics test checks), and the loaders of the shipped files
// for the tests whose subject is a shipped file.
#ifndef BOOMERANG_TESTS_TEST_PROBLEMS_H_
#define BOOMERANG_TESTS_TEST_PROBLEMS_H_

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "boomerang/core/units.h"
#include "boomerang/io/problem_file.h"
#include "boomerang/model/problem.h"
#include "boomerang/options/dispersion_spec.h"
#include "source_paths.h"

namespace boomerang::testing {

// The paper's boomerang and standard throw (model.md §5): (beta, i, theta) = (180, 10, 90) deg,
// 25 m/s at 20 deg elevation along X, 10 rev/s from 1.5 m, C_L 0.4, C_D 0.1.
inline Problem PaperStandardProblem() {
  Problem p;
  p.name = "paper_standard";
  p.aerodynamics.lift_coefficient = 0.4;
  p.aerodynamics.drag_coefficient = 0.1;
  p.throw_parameters.speed = 25.0;
  p.throw_parameters.elevation = DegreesToRadians(20.0);
  p.throw_parameters.spin_rate = RevPerSecondToRadPerSecond(10.0);
  p.throw_parameters.release_height = 1.5;
  p.throw_parameters.attitude_zxz =
      Eigen::Vector3d(DegreesToRadians(180.0), DegreesToRadians(10.0), DegreesToRadians(90.0));
  return p;
}

// A body in vacuum without gravity: only Euler's equations and the kinematics act.
inline Problem TorqueFreeProblem() {
  Problem p = PaperStandardProblem();
  p.environment.air_density = 0.0;
  p.environment.gravity = 0.0;
  p.throw_parameters.release_height = 100.0;
  return p;
}

// The Azuma-type two-blade boomerang of issue 4 (blade 0.30 m, chord 0.0488 m, 130 g, folded at
// 120 deg), blade elements with the Hess polar of the Azuma-based codes (C_L0 0.35, slope 5.9 per
// rad, C_D0 0.02, stall at 12 deg over 8 deg), thrown the sport way; the tip loss and inflow of
// the library's defaults.
inline Problem AzumaVShapeProblem() {
  Problem p;
  p.name = "azuma_v_shape";
  p.boomerang.planform = PlanformKind::kVShape;
  p.boomerang.arm_length = 0.30;
  p.boomerang.arm_width = 0.0488;
  p.boomerang.fold_angle = DegreesToRadians(120.0);
  p.boomerang.mass = 0.130;
  p.aerodynamics.model = AerodynamicModel::kBladeElement;
  p.aerodynamics.polar.kind = PolarKind::kHess;
  p.aerodynamics.polar.lift_at_zero = 0.35;
  p.aerodynamics.polar.lift_slope = 5.9;
  p.aerodynamics.polar.drag_minimum = 0.02;
  p.aerodynamics.polar.drag_factor = 0.05;
  p.aerodynamics.polar.stall_angle = DegreesToRadians(12.0);
  p.aerodynamics.polar.stall_blend = DegreesToRadians(8.0);
  p.throw_parameters.speed = 25.0;
  p.throw_parameters.spin_rate = RevPerSecondToRadPerSecond(10.0);
  p.throw_parameters.layover = DegreesToRadians(15.0);
  p.throw_parameters.elevation = DegreesToRadians(5.0);
  p.throw_parameters.release_height = 1.5;
  return p;
}

// Tests about answers set no binding wall-clock limit, so that the same seed gives the same
// answer however loaded the machine is (the sanitizer pass runs beside other work); how a limit
// binds is tested on a SimulatedClock (simulated_clock.h).
// A practised thrower's throw-to-throw scatter of a sport boomerang: speed 1 m/s, elevation 2 deg,
// layover 3 deg, spin 0.5 rev/s, horizontal gusts 0.5 m/s (the integrator-tolerance tests'
// scattered throws; docs/dispersion.md's table was measured with it).
inline DispersionSpec SportThrowersScatter() {
  DispersionSpec spec;
  spec.speed_sd = 1.0;
  spec.elevation_sd = DegreesToRadians(2.0);
  spec.layover_sd = DegreesToRadians(3.0);
  spec.spin_rate_sd = RevPerSecondToRadPerSecond(0.5);
  spec.gust_horizontal_sd = 0.5;
  return spec;
}

inline OptimizerOptions WithoutTimeLimit(OptimizerOptions options = {}) {
  options.max_time_s = std::numeric_limits<double>::infinity();
  return options;
}
inline FamilyOptions WithoutTimeLimit(FamilyOptions options) {
  options.max_time_s = std::numeric_limits<double>::infinity();
  return options;
}

// A problem file shipped in problems/, read as the CLI reads it (for the tests whose subject is a
// shipped file: the README's default problem, the paper's Figure 9), with its optimizer settings
// WithoutTimeLimit.
inline ProblemFile LoadShippedProblemFile(const std::string& file_name,
                                          const std::vector<std::string>& overrides = {}) {
  ProblemFile f;
  std::string error;
  const std::string path = SourceDir() + "/problems/" + file_name;
  EXPECT_TRUE(LoadProblemFile(path, overrides, &f, &error)) << error;
  f.optimizer = WithoutTimeLimit(f.optimizer);
  return f;
}

// paper_calm's returning throw, with a scatter under which it is caught about half the time.
inline ProblemFile ScatteredCalmProblem(int robust_samples) {
  ProblemFile file = testing::LoadShippedProblemFile("paper_calm.toml");
  file.dispersion.spin_rate_sd = RevPerSecondToRadPerSecond(0.3);
  file.dispersion.layover_sd = DegreesToRadians(2.0);
  file.dispersion.gust_horizontal_sd = 0.3;
  file.dispersion.samples = 300;
  file.problem.objective.robust = true;
  file.problem.objective.robust_samples = robust_samples;
  return file;
}

// Its problem alone, for the tests that only fly it.
inline Problem LoadShippedProblem(const std::string& file_name,
                                  const std::vector<std::string>& overrides = {}) {
  return LoadShippedProblemFile(file_name, overrides).problem;
}

}  // namespace boomerang::testing

#endif  // BOOMERANG_TESTS_TEST_PROBLEMS_H_
