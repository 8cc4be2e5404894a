// Replays every input kept in tests/fuzz_regressions/ (inputs that once crashed, hung or were
// mishandled, and hand-written hostile ones) through the problem-file reader: each is accepted
// or refused with a message, and none throws.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "boomerang/flight/simulation.h"
#include "boomerang/io/problem_file.h"
#include "source_paths.h"

namespace boomerang {
namespace {

TEST(FuzzRegressions, EveryKeptInputIsAcceptedOrRefusedWithAMessage) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::SourceDir()) / "tests" / "fuzz_regressions";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    ProblemFile file;
    std::string error;
    bool accepted = false;
    EXPECT_NO_THROW(accepted = ParseProblemText(text.str(), entry.path().filename().string(), {},
                                                &file, &error))
        << entry.path();
    if (!accepted) {
      EXPECT_FALSE(error.empty()) << entry.path();
    } else if (IsValid(file.problem, &error)) {
      file.problem.simulation.max_steps = 20000;
      const FlightResult r = Simulate(file.problem);
      EXPECT_FALSE(r.Message().empty()) << entry.path();
    }
    ++count;
  }
  EXPECT_GE(count, 6) << "the kept inputs are missing";
}

}  // namespace
}  // namespace boomerang
