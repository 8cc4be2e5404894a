// The simulator's layer on its own: this test binary links boomerang::simulation and nothing of
// the search layer (no Ceres, no NLopt; tests/CMakeLists.txt), so that it fails to link the day
// a problem file or a flight starts to need the optimizer. It reads a shipped problem and flies
// it, as a user of the simulator alone would.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "boomerang/flight/simulation.h"
#include "boomerang/io/problem_file.h"
#include "source_paths.h"

namespace boomerang {
namespace {

TEST(SimulationLayer, ReadsAProblemFileAndFliesItWithoutTheSearchLayer) {
  const std::string path = testing::SourceDir() + "/problems/paper_standard.toml";
  ProblemFile file;
  std::string error;
  ASSERT_TRUE(LoadProblemFile(path, {}, &file, &error)) << error;
  const FlightResult flight = Simulate(file.problem);
  // A flight of the paper's standard throw ends with a reason and finite figures.
  EXPECT_GT(flight.flight_time, 0.0);
  EXPECT_TRUE(std::isfinite(flight.max_height));
  EXPECT_FALSE(flight.Message().empty());
}

}  // namespace
}  // namespace boomerang
