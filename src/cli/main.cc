// The `boomerang` command line. Library code does not print; this file and the commands do.
// Exit status: 0 success, 1 a well-posed question without a satisfying answer (optimize),
// 2 bad input (file, key, value, option, output path).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli/optimize_command.h"
#include "cli/simulate_command.h"

int main(int argc, char** argv) {
  CLI::App app{"boomerang: boomerang flight simulator and launch-condition optimizer"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "boomerang 0.1.0");

  boomerang::cli::SimulateArguments simulate;
  CLI::App* simulate_command =
      app.add_subcommand("simulate", "Fly the throw of a problem file and report the flight");
  simulate_command->add_option("file", simulate.problem_file, "Problem file (TOML)")->required();
  simulate_command->add_flag("--json", simulate.json, "Print one JSON object instead of words");
  simulate_command->add_option("--csv", simulate.csv_path,
                               "Write the trajectory as CSV to this path");
  simulate_command
      ->add_option("--set", simulate.overrides,
                   "Override a key of the file, e.g. --set throw.speed=22")
      ->take_all();

  boomerang::cli::OptimizeArguments optimize;
  CLI::App* optimize_command = app.add_subcommand(
      "optimize", "Find how to throw so that the boomerang comes back to the catch point");
  optimize_command->add_option("file", optimize.problem_file, "Problem file (TOML)")->required();
  optimize_command->add_flag("--json", optimize.json, "Print one JSON object instead of words");
  optimize_command->add_option("--csv", optimize.csv_path,
                               "Write the best throw's trajectory as CSV to this path");
  optimize_command
      ->add_option("--set", optimize.overrides,
                   "Override a key of the file, e.g. --set optimize.tolerance=0.001")
      ->take_all();
  optimize_command->add_option("--seed", optimize.seed,
                               "Seed of the stochastic global algorithms (optimize.seed)");
  optimize_command->add_flag("--quiet", optimize.quiet, "No progress on stderr");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "boomerang: " << e.what() << "\n"
              << "Run with --help for usage.\n";
    return 2;
  }
  // The commands report every expected failure themselves; anything that still escapes (such as
  // running out of memory) ends with a message and status 2 rather than an abort.
  try {
    if (simulate_command->parsed()) return boomerang::cli::RunSimulate(simulate);
    if (optimize_command->parsed()) return boomerang::cli::RunOptimize(optimize);
  } catch (const std::exception& e) {
    std::cerr << "boomerang: error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
