// Replays every input kept in tests/fuzz_regressions/ (inputs that once crashed, hung or were
// mishandled, and hand-written hostile ones) through the problem-file reader (.toml) or the
// polar-table reader (.csv): each is accepted or refused with a message, and none throws.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "boomerang/aero/airfoil_polar.h"
#include "boomerang/core/visible_text.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/io/problem_file.h"
#include "source_paths.h"

namespace boomerang {
namespace {

// A refusal's message shows the control characters it quotes (issue 27): a terminal that prints
// it must not obey the input.
::testing::AssertionResult ShowsItsControlCharacters(const std::string& message) {
  if (internal::WithControlCharactersShown(message) == message) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "a raw control character in: " << internal::WithControlCharactersShown(message);
}

std::string Contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FuzzRegressions, EveryKeptInputIsAcceptedOrRefusedWithAMessage) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::SourceDir()) / "tests" / "fuzz_regressions";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    const std::string text = Contents(entry.path());
    ProblemFile file;
    std::string error;
    bool accepted = false;
    EXPECT_NO_THROW(accepted =
                        ParseProblemText(text, entry.path().filename().string(), {}, &file, &error))
        << entry.path();
    if (!accepted) {
      EXPECT_FALSE(error.empty()) << entry.path();
      EXPECT_TRUE(ShowsItsControlCharacters(error)) << entry.path();
    } else if (IsValid(file.problem, &error)) {
      file.problem.simulation.max_steps = 20000;
      const FlightResult r = Simulate(file.problem);
      EXPECT_FALSE(r.Message().empty()) << entry.path();
    }
    ++count;
  }
  EXPECT_GE(count, 8) << "the kept inputs are missing";
}

// The kept polar tables (.csv), through the polar-table reader: accepted, or refused with
// "file:line: why".
TEST(FuzzRegressions, EveryKeptPolarTableIsAcceptedOrRefusedWithItsLine) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::SourceDir()) / "tests" / "fuzz_regressions";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".csv") continue;
    const std::string name = entry.path().filename().string();
    PolarTable table;
    std::string error;
    bool accepted = false;
    EXPECT_NO_THROW(accepted = ParsePolarTable(Contents(entry.path()), name, &table, &error))
        << name;
    if (!accepted) {
      EXPECT_EQ(error.rfind(name + ":", 0), 0u) << error;
      EXPECT_TRUE(ShowsItsControlCharacters(error)) << name;
    }
    ++count;
  }
  EXPECT_GE(count, 2) << "the kept polar tables are missing";
}

}  // namespace
}  // namespace boomerang
