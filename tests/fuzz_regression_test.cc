// Replays every input kept in tests/fuzz_regressions/ (inputs that once crashed, hung or were
// mishandled, and hand-written hostile ones) through the problem-file reader (.toml) or the
// polar-table reader (.csv): each is accepted or refused with a message, and none throws.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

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

// The kept inputs of tests/fuzz_regressions/ whose names end in `extension`.
std::vector<std::filesystem::path> KeptInputs(std::string_view extension) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::SourceDir()) / "tests" / "fuzz_regressions";
  std::vector<std::filesystem::path> kept;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == extension) kept.push_back(entry.path());
  }
  return kept;
}

TEST(FuzzRegressions, EveryKeptInputIsAcceptedOrRefusedWithAMessage) {
  const std::vector<std::filesystem::path> kept = KeptInputs(".toml");
  for (const std::filesystem::path& path : kept) {
    ProblemFile file;
    std::string error;
    bool accepted = false;
    EXPECT_NO_THROW(
        accepted = ParseProblemText(Contents(path), path.filename().string(), {}, &file, &error))
        << path;
    if (!accepted) {
      EXPECT_FALSE(error.empty()) << path;
      EXPECT_TRUE(ShowsItsControlCharacters(error)) << path;
    } else if (IsValid(file.problem, &error)) {
      file.problem.simulation.max_steps = 20000;
      const FlightResult r = Simulate(file.problem);
      EXPECT_FALSE(r.Message().empty()) << path;
    }
  }
  EXPECT_GE(kept.size(), 8u) << "the kept inputs are missing";
}

// The kept polar tables (.csv), through the polar-table reader: accepted, or refused with
// "file:line: why".
TEST(FuzzRegressions, EveryKeptPolarTableIsAcceptedOrRefusedWithItsLine) {
  const std::vector<std::filesystem::path> kept = KeptInputs(".csv");
  for (const std::filesystem::path& path : kept) {
    const std::string name = path.filename().string();
    PolarTable table;
    std::string error;
    bool accepted = false;
    EXPECT_NO_THROW(accepted = ParsePolarTable(Contents(path), name, &table, &error)) << name;
    if (!accepted) {
      EXPECT_EQ(error.rfind(name + ":", 0), 0u) << error;
      EXPECT_TRUE(ShowsItsControlCharacters(error)) << name;
    }
  }
  EXPECT_GE(kept.size(), 2u) << "the kept polar tables are missing";
}

}  // namespace
}  // namespace boomerang
