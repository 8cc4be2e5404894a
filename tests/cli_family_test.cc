// `boomerang family` end to end (docs/family.md): the words, the JSON, the CSV and the picture
// describe the same members, each of which returns; bad input is refused before any flight and
// nothing is written; without a return to start from it exits 1 and says why; `optimize` with
// objective.prefer reports how it chose. Ctrl-C is in cli_interrupt_test.cc.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "boomerang/objective/throw_objective.h"
#include "cli_runner.h"
#include "plot_test_support.h"
#include "test_problems.h"

namespace boomerang {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::FileBytes;
using testing::kNoTimeLimit;
using testing::ProblemPath;
using testing::RunCli;

fs::path FreshDirectory(const std::string& name) {
  return testing::FreshTestDirectory("boomerang_cli_family_test_" + name);
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The comma-separated fields of a CSV line (no quoting in these files).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// The family's own wall-clock limit is lifted too (testing::kNoFamilyTimeLimit): on a slow or
// loaded machine it would cut the tracing short and change the members, the words and the exit
// status these tests check.
using testing::kNoFamilyTimeLimit;

// paper_wind.toml from near its answer (docs/optimizer.md, to the digits shown): the [throw]
// returns within optimize.tolerance (1 cm), so it is the family's start; optimize's polish alone
// starts from it.
const std::string kWind = ProblemPath("paper_wind.toml") + kNoTimeLimit + kNoFamilyTimeLimit +
                          " --set optimize.global_algorithm=none --set throw.elevation_deg=20.56"
                          " --set throw.azimuth_deg=-133.37 --set throw.layover_deg=75.12";

TEST(FamilyCli, JsonCsvAndPictureDescribeTheSameMembersAndEachReturns) {
  const fs::path dir = FreshDirectory("outputs");
  const fs::path csv = dir / "family.csv";
  const fs::path svg = dir / "family.svg";
  const bool gnuplot = plot::FindExecutableOnPath("gnuplot").has_value();
  const CommandResult r = RunCli("family " + kWind + " --json --csv " + csv.string() +
                                 (gnuplot ? " --plot " + svg.string() : ""));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("termination").at("type"), "traced");
  EXPECT_EQ(j.at("start"), "the [throw], which returns");
  const nlohmann::json& members = j.at("members");
  ASSERT_GE(members.size(), 3u);
  // The file's free parameters, as the optimizer counts them (every parameter with a range).
  const Problem wind = testing::LoadShippedProblem("paper_wind.toml");
  const size_t free_count = ThrowObjective(wind, wind.simulation).num_free();
  EXPECT_EQ(j.at("free_parameters").size(), free_count);
  for (const nlohmann::json& m : members) {
    EXPECT_LE(m.at("flight").at("miss_distance").get<double>(), 0.01);  // optimize.tolerance
    EXPECT_EQ(m.at("flight").at("return_kind"), "closest_approach");
    EXPECT_EQ(m.at("forgiveness").at("sensitivity").size(), free_count);
    EXPECT_TRUE(m.at("forgiveness").at("catch_probability").is_null());  // no [dispersion]
    EXPECT_TRUE(m.at("direction_from_wind_deg").is_number());
  }
  for (const char* prefer : {"first_found", "most_forgiving", "gentlest_catch", "typical_throw"}) {
    const int member = j.at("preferred").at(prefer);
    EXPECT_GE(member, 0) << prefer;
    EXPECT_LT(member, static_cast<int>(members.size())) << prefer;
  }
  EXPECT_EQ(j.at("preferred").at("first_found"), j.at("start_member"));
  // Each member's own flight, and two for each of its free parameters' sensitivities.
  const nlohmann::json& evaluations = j.at("evaluations");
  EXPECT_EQ(evaluations.at("member_flights").get<size_t>(), members.size());
  EXPECT_EQ(evaluations.at("sensitivity_flights").get<size_t>(), 2 * free_count * members.size());
  // One CSV row per member, in the same order, with the same numbers (17 digits).
  const std::vector<std::string> rows = Lines(FileBytes(csv.string()));
  ASSERT_EQ(rows.size(), members.size() + 1);
  const std::vector<std::string> header = Fields(rows[0]);
  const auto column = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  ASSERT_LT(column("miss_m"), static_cast<long>(header.size()));
  ASSERT_LT(column("horizontal_miss_per_layover_deg"), static_cast<long>(header.size()));
  for (size_t k = 0; k < members.size(); ++k) {
    const std::vector<std::string> row = Fields(rows[k + 1]);
    ASSERT_EQ(row.size(), header.size()) << rows[k + 1];
    EXPECT_EQ(std::stod(row[column("miss_m")]),
              members[k].at("flight").at("miss_distance").get<double>());
    EXPECT_EQ(std::stod(row[column("layover_deg")]),
              members[k].at("throw").at("layover_deg").get<double>());
    EXPECT_EQ(row[column("catch_probability")], "");
  }
  if (gnuplot) {
    const std::string bytes = FileBytes(svg.string());
    EXPECT_TRUE(testing::IsWholeSvg(bytes));
    EXPECT_EQ(testing::SeriesPerPanel(bytes).size(), 4u);
    EXPECT_NE(bytes.find("throwers' 30-70 deg"), std::string::npos);
  }
}

TEST(FamilyCli, WordsGiveTheTableThePicksAndWhereTheThrowersRuleLies) {
  const CommandResult r = RunCli("family " + kWind + " --quiet");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* words :
       {"returning throws on 1 curve (traced)", "direction from the wind",
        "  forgiving:", "first_found", "most_forgiving", "gentlest_catch", "typical_throw",
        "The throwers' 30-70 deg to the right of the wind", "objective.prefer would pick"}) {
    EXPECT_NE(r.out.find(words), std::string::npos) << words << "\n" << r.out;
  }
  EXPECT_EQ(r.err, "");  // --quiet: no progress
}

// From --set (the message names the option) and from the file (its path, line and key).
TEST(FamilyCli, BadInputIsRefusedBeforeAnyFlightNamingTheKeyAndWritesNothing) {
  const fs::path dir = FreshDirectory("bad");
  const std::string outputs =
      " --csv " + (dir / "f.csv").string() + " --plot " + (dir / "f.svg").string();
  for (const auto& [set, words] : std::vector<std::pair<std::string, std::string>>{
           {"family.max_members=0", "must be in [1, 100000]"},
           {"family.max_turn_deg=90", "must be in (0, 45] (deg)"},
           {"family.step=0.2", "family.min_step <= family.step <= family.max_step"},
           {"family.speling=1", "unknown key 'family.speling'"}}) {
    const CommandResult r = RunCli("family " + kWind + outputs + " --set " + set);
    EXPECT_EQ(r.exit_status, 2) << set;
    EXPECT_NE(r.err.find(set.substr(0, set.find('='))), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  const fs::path file = dir / "bad_family.toml";
  {
    std::ofstream out(file);
    out << FileBytes(ProblemPath("paper_wind.toml")) << "\n[family]\nmesh_values = 21\n";
  }
  const CommandResult r = RunCli("family " + file.string() + outputs);
  EXPECT_EQ(r.exit_status, 2);
  for (const std::string& words :
       {file.string(), std::string("family.mesh_values"), std::string("must be in [1, 20]")}) {
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  }
  EXPECT_TRUE(r.out.empty()) << r.out;
  fs::remove(file);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(FamilyCli, WithoutAReturnToStartFromItExitsOneAndSaysWhy) {
  const fs::path csv = FreshDirectory("none") / "f.csv";
  const CommandResult r = RunCli("family " + ProblemPath("vacuum_no_return.toml") + kNoTimeLimit +
                                 kNoFamilyTimeLimit + " --quiet --csv " + csv.string());
  EXPECT_EQ(r.exit_status, 1) << r.err;
  EXPECT_NE(r.err.find("no family"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(csv));
}

TEST(FamilyCli, OptimizeWithPreferSaysWhichMemberItChoseAndWhy) {
  const CommandResult r =
      RunCli("optimize " + kWind + " --json --set objective.prefer=gentlest_catch");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_LE(j.at("miss_distance").get<double>(), 0.01);
  const nlohmann::json& family = j.at("family");
  EXPECT_EQ(family.at("prefer"), "gentlest_catch");
  EXPECT_GT(family.at("members").get<int>(), 1);
  EXPECT_NE(family.at("chosen_figure").get<std::string>().find("catch speed"), std::string::npos);
  // The figures in words ("catch speed 22.40 m/s", two decimals): the chosen one is the
  // reported flight's, and no faster than the search's own answer's.
  const auto speed = [&](const char* key) {
    return std::stod(family.at(key).get<std::string>().substr(std::string("catch speed ").size()));
  };
  // Half a unit of the second decimal the words print.
  EXPECT_NEAR(speed("chosen_figure"), j.at("flight").at("return").at("speed").get<double>(), 0.005);
  EXPECT_LE(speed("chosen_figure"), speed("first_found_figure"));
}

}  // namespace
}  // namespace boomerang
