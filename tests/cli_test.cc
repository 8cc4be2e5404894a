// The command line end to end: the binary is run as a user would run it.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "boomerang/core/units.h"
#include "boomerang/dispersion/dispersion.h"
#include "boomerang/flight/simulation.h"
#include "cli_runner.h"
#include "test_problems.h"

namespace boomerang {
namespace {

namespace fs = std::filesystem;

using testing::CommandResult;
using testing::kNoTimeLimit;
using testing::ProblemPath;
using testing::RunCli;
using testing::TempPath;

TEST(Cli, SimulateJsonHasTheDocumentedFieldsAndTheLibrarysNumbers) {
  const CommandResult r = RunCli("simulate " + ProblemPath("paper_standard.toml") + " --json");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"mass", "cg_offset", "inertia", "flight_time", "max_height", "max_range",
                          "end_reason", "return", "landing_point"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"time", "point", "miss_vector", "miss_distance", "speed"}) {
    EXPECT_TRUE(j["return"].contains(key)) << key;
  }
  ASSERT_EQ(j["inertia"].size(), 3u);
  ASSERT_EQ(j["inertia"][0].size(), 3u);
  // The CLI adds nothing to the physics: its numbers are the library's, to the last digit
  // (JSON doubles round-trip exactly).
  const FlightResult flight = Simulate(testing::LoadShippedProblem("paper_standard.toml"));
  EXPECT_EQ(j["flight_time"].get<double>(), flight.flight_time);
  EXPECT_EQ(j["max_height"].get<double>(), flight.max_height);
  EXPECT_EQ(j["return"]["miss_distance"].get<double>(), flight.return_point.miss_distance);
  EXPECT_EQ(j["end_reason"].get<std::string>(), "landed");
  EXPECT_EQ(j["landing_point"][0].get<double>(), (*flight.landing_point)(0));
}

TEST(Cli, SetOverridesAKeyOfTheFile) {
  const CommandResult r = RunCli("simulate " + ProblemPath("paper_standard.toml") +
                                 " --json --set throw.speed=22 --set simulation.integrator=rk4");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const Problem p = testing::LoadShippedProblem("paper_standard.toml",
                                                {"throw.speed=22", "simulation.integrator=rk4"});
  EXPECT_EQ(p.throw_parameters.speed, 22.0);
  EXPECT_EQ(p.simulation.integrator, IntegratorType::kRk4);
  EXPECT_EQ(j["flight_time"].get<double>(), Simulate(p).flight_time);
  EXPECT_NE(j["flight_time"].get<double>(),
            Simulate(testing::LoadShippedProblem("paper_standard.toml")).flight_time);
}

TEST(Cli, WordsByDefault) {
  const CommandResult r = RunCli("simulate " + ProblemPath("paper_standard.toml"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("went out"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("from the catch point"), std::string::npos) << r.out;
}

TEST(Cli, CsvHasAHeaderWithUnitsAndOneRowPerSample) {
  const fs::path csv = TempPath("flight.csv");
  fs::remove(csv);
  const CommandResult r =
      RunCli("simulate " + ProblemPath("paper_standard.toml") + " --csv " + csv.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,z_m,vx_mps", 0), 0u) << header;
  EXPECT_NE(header.find("inclination_deg"), std::string::npos);
  const FlightResult flight = Simulate(testing::LoadShippedProblem("paper_standard.toml"));
  size_t rows = 0;
  std::string line, last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, flight.samples.size());
  EXPECT_DOUBLE_EQ(std::stod(last.substr(0, last.find(','))), flight.flight_time);
  // Every column of the header on every row; the energy, last, is the flight's own.
  EXPECT_EQ(std::count(last.begin(), last.end(), ','),
            std::count(header.begin(), header.end(), ','));
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "energy_j");
  EXPECT_DOUBLE_EQ(std::stod(last.substr(last.rfind(',') + 1)), flight.energy.final);
}

TEST(Cli, BadInputExitsWithStatus2AndNamesTheKey) {
  const CommandResult r =
      RunCli("simulate " + ProblemPath("paper_standard.toml") + " --set throw.speed=-1");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("throw.speed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[0, 200]"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());

  const fs::path bad = TempPath("bad.toml");
  std::ofstream(bad) << "[throw]\nspeed = 20\nspin_rev_per_s = \"fast\"\n";
  const CommandResult b = RunCli("simulate " + bad.string());
  EXPECT_EQ(b.exit_status, 2);
  EXPECT_NE(b.err.find(bad.string() + ":3:"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("throw.spin_rev_per_s"), std::string::npos) << b.err;

  EXPECT_EQ(RunCli("simulate").exit_status, 2);
  EXPECT_EQ(
      RunCli("simulate " + ProblemPath("paper_standard.toml") + " --no-such-flag").exit_status, 2);
  EXPECT_EQ(RunCli("fly " + ProblemPath("paper_standard.toml")).exit_status, 2);
}

// A mistyped command line names the word and the nearest valid one; a bad option value names the
// option, its range and what was given.
TEST(Cli, MistypedCommandsAndOptionsGetTheNearestValidOne) {
  const std::string file = " " + ProblemPath("paper_standard.toml");
  const CommandResult command = RunCli("simulat" + file);
  EXPECT_EQ(command.exit_status, 2);
  EXPECT_NE(command.err.find("unknown command 'simulat'"), std::string::npos) << command.err;
  EXPECT_NE(command.err.find("did you mean 'simulate'?"), std::string::npos) << command.err;
  const CommandResult first = RunCli("--plot x.svg simulate" + file);
  EXPECT_EQ(first.exit_status, 2);
  EXPECT_NE(first.err.find("unknown option '--plot' before the command"), std::string::npos)
      << first.err;
  EXPECT_EQ(RunCli("--version").exit_status, 0);
  const CommandResult option = RunCli("simulate" + file + " --plto x.svg");
  EXPECT_EQ(option.exit_status, 2);
  EXPECT_NE(option.err.find("unknown option '--plto'; did you mean '--plot'?"), std::string::npos)
      << option.err;
  const CommandResult interval = RunCli("simulate" + file + " --plot-interval abc");
  EXPECT_EQ(interval.exit_status, 2);
  EXPECT_NE(interval.err.find("--plot-interval"), std::string::npos) << interval.err;
  EXPECT_NE(interval.err.find("[0, 1000000] s, not 'abc'"), std::string::npos) << interval.err;
  // 2^53 + 1: a whole number past the largest seed, which a double would round onto it.
  for (const char* seed : {"abc", "1.5", "-1", "9007199254740993"}) {
    const CommandResult r =
        RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit + " --seed " + seed);
    EXPECT_EQ(r.exit_status, 2) << seed;
    EXPECT_NE(r.err.find("--seed: must be a whole number in [0, "), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

// An output path that cannot be written is refused before the search, not after it.
TEST(Cli, AnUnwritableOutputIsRefusedBeforeAnyWork) {
  const fs::path missing_dir = TempPath("no_such_dir_either");
  for (const char* option : {"--csv", "--plot", "--report"}) {
    const fs::path target = missing_dir / (std::string("out") + (option[2] == 'r'   ? ".html"
                                                                 : option[2] == 'p' ? ".svg"
                                                                                    : ".csv"));
    const CommandResult r = RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit +
                                   " " + option + " " + target.string());
    EXPECT_EQ(r.exit_status, 2) << option;
    EXPECT_NE(r.err.find(std::string(option) + " " + target.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("stage"), std::string::npos) << "no search ran: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  const CommandResult directory = RunCli("dispersion " + ProblemPath("paper_calm_dispersion.toml") +
                                         " --csv " + fs::temp_directory_path().string());
  EXPECT_EQ(directory.exit_status, 2);
  EXPECT_NE(directory.err.find("is a directory"), std::string::npos) << directory.err;
  EXPECT_FALSE(fs::exists(missing_dir));
}

// Item 7 of issue 11: a key of a megabyte (the file is still under the 1 MiB limit) is an unknown
// key, said in a line: the file and line, and the key's start only. (It took a minute and 255 MB
// in the did-you-mean search, and the message repeated the whole key.)
TEST(Cli, AMegabyteKeyIsRefusedWithAShortMessage) {
  const fs::path file = TempPath("megabyte_key.toml");
  std::ofstream(file) << "[throw]\n" << std::string(1'000'000, 'k') << " = 1\n";
  ASSERT_LT(fs::file_size(file), std::size_t{1} << 20);
  const CommandResult r = RunCli("simulate " + file.string());
  fs::remove(file);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find(file.string() + ":2: unknown key 'throw.kkkk"), std::string::npos)
      << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("(1000000 characters)"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 1000u);
  // The same for an option, a command and a --set key of 100 kB (an argument's limit is 128 kB).
  const std::string huge(100'000, 'x');
  for (const std::string& arguments :
       {"simulate " + ProblemPath("paper_standard.toml") + " --" + huge, huge,
        "simulate " + ProblemPath("paper_standard.toml") + " --set throw." + huge + "=1",
        "optimize " + ProblemPath("paper_calm.toml") + " --seed " + huge}) {
    const CommandResult long_word = RunCli(arguments);
    EXPECT_EQ(long_word.exit_status, 2);
    EXPECT_NE(long_word.err.find("characters)"), std::string::npos) << long_word.err.substr(0, 300);
    EXPECT_LT(long_word.err.size(), 1000u) << long_word.err.substr(0, 300);
  }
}

// The flight in words, in the order it happened, with the attitude it was thrown at.
TEST(Cli, SimulateTellsTheFlightInTheOrderItHappened) {
  const Problem standard = testing::LoadShippedProblem("paper_standard.toml");
  const FlightResult flight = Simulate(standard);
  ASSERT_EQ(flight.return_point.kind, ReturnKind::kClosestApproach);
  ASSERT_EQ(flight.end_reason, FlightEndReason::kLanded);
  const CommandResult r = RunCli("simulate " + ProblemPath("paper_standard.toml"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("attitude ZXZ ("), std::string::npos) << r.out;
  const size_t out = r.out.find("went out");
  const size_t back = r.out.find("On the way back");
  const size_t end = r.out.find(fmt::format("It landed after {:.2f} s.", flight.flight_time));
  ASSERT_NE(out, std::string::npos) << r.out;
  ASSERT_NE(back, std::string::npos) << r.out;
  ASSERT_NE(end, std::string::npos) << r.out;
  EXPECT_LT(out, back);
  EXPECT_LT(back, end);

  // Cut short by simulation.max_time: still flying, said as a sentence.
  const CommandResult cut =
      RunCli("simulate " + ProblemPath("paper_standard.toml") + " --set simulation.max_time=1");
  ASSERT_EQ(cut.exit_status, 0) << cut.err;
  EXPECT_NE(cut.out.find("It was still flying at the time limit of 1.00 s."), std::string::npos)
      << cut.out;

  const Problem calm = testing::LoadShippedProblem("paper_calm.toml");
  const CommandResult c = RunCli("simulate " + ProblemPath("paper_calm.toml"));
  ASSERT_EQ(c.exit_status, 0) << c.err;
  EXPECT_NE(c.out.find(
                fmt::format("layover {:.1f} deg", RadiansToDegrees(calm.throw_parameters.layover))),
            std::string::npos)
      << c.out;
}

TEST(Cli, AFailedRunLeavesNoFileAndKeepsAnExistingOne) {
  const fs::path csv = TempPath("kept.csv");
  std::ofstream(csv) << "previous content\n";
  // Bad input: the run stops before anything is written.
  EXPECT_EQ(RunCli("simulate " + ProblemPath("paper_standard.toml") +
                   " --set throw.speed=nan --csv " + csv.string())
                .exit_status,
            2);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "previous content");
  // An unwritable destination: status 2, a message naming it, nothing left behind.
  const fs::path missing_dir = TempPath("no_such_dir") / "flight.csv";
  const CommandResult r =
      RunCli("simulate " + ProblemPath("paper_standard.toml") + " --csv " + missing_dir.string());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find(missing_dir.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(missing_dir.parent_path()));
}

TEST(Cli, OptimizeJsonReportsAConvergedThrowAndExitsZero) {
  const CommandResult r =
      RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit + " --json --quiet");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "--quiet prints no progress: " << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"throw", "miss_distance", "flight", "termination", "evaluations", "wall_time_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"release_height", "speed", "elevation_deg", "azimuth_deg", "layover_deg",
                          "spin_rev_per_s", "spin_phase_deg", "pitch_deg"}) {
    EXPECT_TRUE(j["throw"].contains(key)) << key;
  }
  EXPECT_EQ(j["termination"]["type"], "converged");
  EXPECT_LE(j["miss_distance"].get<double>(), 0.01);
  EXPECT_EQ(j["flight"]["return"]["miss_distance"], j["miss_distance"]);
  EXPECT_GT(j["evaluations"]["global"].get<long>(), 0);
}

// The answer's throw, written back into the file with --set, flies back to the hand.
TEST(Cli, TheOptimizedThrowFliesBackWhenSimulated) {
  const CommandResult r =
      RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit + " --json --quiet");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json t = nlohmann::json::parse(r.out)["throw"];
  std::string sets;
  for (const auto& [key, value] : t.items()) {
    sets += fmt::format(" --set throw.{}={:.17g}", key, value.get<double>());
  }
  const CommandResult sim = RunCli("simulate " + ProblemPath("paper_calm.toml") + " --json" + sets);
  ASSERT_EQ(sim.exit_status, 0) << sim.err;
  // Degrees and rev/s printed to 17 digits round-trip to within an ulp of the radians, so the
  // flight is the optimized one to within the integrator's tolerance.
  EXPECT_LE(nlohmann::json::parse(sim.out)["return"]["miss_distance"].get<double>(), 0.01);
}

TEST(Cli, OptimizeWithoutAnAnswerExitsOneAndSaysWhy) {
  const CommandResult r =
      RunCli("optimize " + ProblemPath("vacuum_no_return.toml") + kNoTimeLimit + " --quiet");
  EXPECT_EQ(r.exit_status, 1) << r.err;
  EXPECT_NE(r.out.find("no returning throw found"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Why:"), std::string::npos) << r.out;
}

TEST(Cli, OptimizeRejectsAnUnknownAlgorithmWithTheValidNames) {
  const CommandResult r = RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit +
                                 " --set optimize.global_algorithm=GN_DIRECT_X");
  EXPECT_EQ(r.exit_status, 2);
  for (const char* name : {"GN_DIRECT_L", "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "G_MLSL_LDS"}) {
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  }
}

// The same problem and seed give byte-identical JSON across runs and thread counts; the one
// field that measures the machine, wall_time_s, is taken out before comparing.
TEST(Cli, JsonIsByteIdenticalAcrossRunsAndThreadCounts) {
  const std::string base = "optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit +
                           " --json --quiet --set optimize.max_evaluations=300 --seed 3"
                           " --set optimize.global_algorithm=GN_CRS2_LM";
  auto without_timing = [](const std::string& text) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
    j.erase("wall_time_s");
    return j.dump(2);
  };
  const CommandResult a = RunCli(base);
  const CommandResult b = RunCli(base);
  const CommandResult c = RunCli(base + " --set optimize.num_threads=1");
  ASSERT_LE(a.exit_status, 1) << a.err;
  EXPECT_EQ(without_timing(a.out), without_timing(b.out));
  EXPECT_EQ(without_timing(a.out), without_timing(c.out));
  const std::string sim = "simulate " + ProblemPath("paper_standard.toml") + " --json";
  EXPECT_EQ(RunCli(sim).out, RunCli(sim).out);
}

// The robust comparison's documented JSON (docs/dispersion.md), with the catch measure's extra
// fields; small settings, since only the report's form is under test here.
TEST(Cli, RobustJsonHasTheDocumentedFields) {
  const CommandResult r =
      RunCli("optimize " + ProblemPath("paper_calm_dispersion.toml") + kNoTimeLimit +
             " --json --quiet --set objective.robust=true"
             " --set objective.robust_measure=catch_probability --set objective.robust_samples=2"
             " --set optimize.max_local_iterations=3 --set dispersion.samples=50");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json robust = nlohmann::json::parse(r.out).at("robust");
  EXPECT_EQ(robust.at("measure"), "catch_probability");
  EXPECT_EQ(robust.at("common_samples"), 2);
  for (const char* key : {"throw", "miss_distance", "mean_squared_miss", "catch_probability",
                          "smoothed_catch_probability", "rms_miss", "evaluations", "termination"}) {
    EXPECT_TRUE(robust.contains(key)) << key;
  }
  for (const char* key : {"mean_squared_miss", "smoothed_catch_probability", "rms_miss"}) {
    EXPECT_TRUE(robust[key].contains("nominal") && robust[key].contains("robust")) << key;
  }
}

// With objective.robust the answer asked for is the robust throw: it is the headline, its own
// flight is described and checked against the constraints, and its JSON carries that flight
// (issue 11, item 10).
TEST(Cli, TheRobustThrowIsTheHeadlineWithItsOwnFlight) {
  const std::string command =
      "optimize " + ProblemPath("paper_calm_dispersion.toml") + kNoTimeLimit +
      " --quiet --set objective.robust=true --set objective.robust_samples=2"
      " --set optimize.max_local_iterations=3 --set dispersion.samples=50";
  const CommandResult json = RunCli(command + " --json");
  ASSERT_EQ(json.exit_status, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  const nlohmann::json& robust = j.at("robust");
  for (const char* key : {"flight", "constraint_violations", "at_bounds", "time_limit_reached"}) {
    EXPECT_TRUE(robust.contains(key)) << key;
  }
  EXPECT_EQ(robust.at("flight").at("return").at("miss_distance"), robust.at("miss_distance"));
  const CommandResult words = RunCli(command);
  ASSERT_EQ(words.exit_status, 0) << words.err;
  EXPECT_EQ(
      words.out.rfind("paper_calm_dispersion: throw it like this (the most forgiving throw", 0), 0u)
      << words.out;
  // The headline's speed is the robust throw's, and the nominal one is still compared below.
  const std::string headline = words.out.substr(0, words.out.find("Predicted flight"));
  EXPECT_NE(headline.find(
                fmt::format("speed      {:.1f} m/s", robust.at("throw").at("speed").get<double>())),
            std::string::npos)
      << headline;
  EXPECT_NE(words.out.find("Predicted flight, thrown exactly:"), std::string::npos);
  EXPECT_NE(words.out.find("beside the nominal one"), std::string::npos) << words.out;
}

// A free parameter that ends on its bound is said so: the search was held there.
TEST(Cli, AParameterOnItsBoundIsMarked) {
  // Speed held to [10, 11] m/s: too slow for a return, so the search presses on the upper bound.
  const CommandResult r =
      RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit +
             " --quiet --json --set 'optimize.bounds.speed=[10, 11]'"
             " --set optimize.max_evaluations=100 --set optimize.max_local_iterations=5");
  ASSERT_LE(r.exit_status, 1) << r.err;
  const nlohmann::json at = nlohmann::json::parse(r.out).at("at_bounds");
  bool speed_at_upper = false;
  for (const auto& contact : at) {
    speed_at_upper =
        speed_at_upper || (contact.at("parameter") == "speed" && contact.at("bound") == "upper");
  }
  EXPECT_TRUE(speed_at_upper) << r.out;
  const CommandResult words =
      RunCli("optimize " + ProblemPath("paper_calm.toml") + kNoTimeLimit +
             " --quiet --set 'optimize.bounds.speed=[10, 11]'"
             " --set optimize.max_evaluations=100 --set optimize.max_local_iterations=5");
  EXPECT_NE(words.out.find("11.0 m/s (at its upper bound in [optimize.bounds])"), std::string::npos)
      << words.out;
}

TEST(Cli, DispersionJsonIsTheSameOnOneAndTwoThreads) {
  const std::string command = "dispersion " + ProblemPath("paper_calm_dispersion.toml") +
                              " --json --set dispersion.samples=40 --threads ";
  const CommandResult one = RunCli(command + "1");
  const CommandResult two = RunCli(command + "2");
  ASSERT_EQ(one.exit_status, 0) << one.err;
  ASSERT_EQ(two.exit_status, 0) << two.err;
  nlohmann::json a = nlohmann::json::parse(one.out);
  nlohmann::json b = nlohmann::json::parse(two.out);
  for (const char* key : {"throw", "nominal_return", "samples", "mean_return_point", "covariance",
                          "ellipses", "catch_probability", "sensitivity"}) {
    EXPECT_TRUE(a.contains(key)) << key;
  }
  EXPECT_EQ(a["samples"]["total"].get<int>(), 40);
  EXPECT_EQ(a["ellipses"].size(), 3u);
  EXPECT_EQ(b["threads"].get<int>(), 2);
  for (nlohmann::json* j : {&a, &b}) {
    j->erase("threads");
    j->erase("wall_time_s");
  }
  EXPECT_EQ(a, b);
}

// The tolerance the flights flew at depends on the model when the file leaves it unset, so the
// words and the JSON say which it was: the paper model's default, then the file's own.
TEST(Cli, DispersionSaysWhichToleranceItFlew) {
  const std::string command =
      "dispersion " + ProblemPath("paper_calm_dispersion.toml") + " --set dispersion.samples=4";
  for (const double tolerance : {DispersionSpec::kSmoothLoadsIntegratorTolerance, 2e-7}) {
    const std::string set =
        tolerance == 2e-7 ? " --set dispersion.integrator_tolerance=2e-7" : std::string();
    const CommandResult words = RunCli(command + set);
    ASSERT_EQ(words.exit_status, 0) << words.err;
    EXPECT_NE(words.out.find(fmt::format("integrator tolerance {:g},", tolerance)),
              std::string::npos)
        << words.out;
    const CommandResult json = RunCli(command + set + " --json");
    ASSERT_EQ(json.exit_status, 0) << json.err;
    EXPECT_EQ(nlohmann::json::parse(json.out)["integrator_tolerance"].get<double>(), tolerance);
  }
}

TEST(Cli, DispersionCsvHasOneRowPerSample) {
  const fs::path csv = TempPath("dispersion.csv");
  fs::remove(csv);
  const CommandResult r = RunCli("dispersion " + ProblemPath("paper_calm_dispersion.toml") +
                                 " --set dispersion.samples=25 --csv " + csv.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("Caught within 2.00 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 sigma"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("sample,release_height_m,speed_m_per_s", 0), 0u) << line;
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 25);
}

TEST(Cli, DispersionBadSettingsExitTwoAndWriteNothing) {
  const fs::path csv = TempPath("dispersion_bad.csv");
  fs::remove(csv);
  const std::string file = ProblemPath("paper_calm_dispersion.toml");
  const CommandResult zero =
      RunCli("dispersion " + file + " --set dispersion.samples=0 --csv " + csv.string());
  EXPECT_EQ(zero.exit_status, 2);
  EXPECT_NE(zero.err.find("dispersion.samples"), std::string::npos) << zero.err;
  EXPECT_FALSE(fs::exists(csv));
  const CommandResult negative =
      RunCli("dispersion " + file + " --set dispersion.spin_sd_rev_per_s=-1");
  EXPECT_EQ(negative.exit_status, 2);
  EXPECT_NE(negative.err.find("[0, 50] (rev/s)"), std::string::npos) << negative.err;
  EXPECT_EQ(RunCli("dispersion " + file + " --threads 0").exit_status, 2);
  const CommandResult zxz = RunCli("dispersion " + ProblemPath("paper_standard.toml") +
                                   " --set dispersion.pitch_sd_deg=1");
  EXPECT_EQ(zxz.exit_status, 2);
  EXPECT_NE(zxz.err.find("attitude_zxz"), std::string::npos) << zxz.err;
}

// A file without scatter is refused before any flight, with what to add.
// --from-optimum without an optimum: the reason, status 1, and no scatter around a throw that
// does not come back.
TEST(Cli, DispersionFromAnOptimumThatDoesNotExistSaysWhyAndStops) {
  const CommandResult r = RunCli("dispersion " + ProblemPath("vacuum_no_return.toml") +
                                 " --from-optimum --set dispersion.speed_sd_m_per_s=1");
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("no dispersion: no returning throw found"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Cli, DispersionWithoutScatterExitsTwo) {
  const CommandResult r = RunCli("dispersion " + ProblemPath("paper_calm.toml"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("nothing to scatter"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("paper_calm.toml"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace boomerang
