// The `boomerang` command line. Library code does not print; this file and the commands do.
// Exit status: 0 success, 1 a well-posed question without a satisfying answer (optimize),
// 2 bad input (file, key, value, option, output path).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli/dispersion_command.h"
#include "cli/optimize_command.h"
#include "cli/simulate_command.h"

namespace {

// The options every command shares: the problem file, --json, --csv and --set.
template <typename Arguments>
CLI::App* AddCommand(CLI::App& app, const char* name, const char* description, Arguments& arguments,
                     const char* csv_help, const char* set_example) {
  CLI::App* command = app.add_subcommand(name, description);
  command->add_option("file", arguments.problem_file, "Problem file (TOML)")->required();
  command->add_flag("--json", arguments.json, "Print one JSON object instead of words");
  command->add_option("--csv", arguments.csv_path, csv_help);
  command
      ->add_option("--set", arguments.overrides,
                   std::string("Override a key of the file, e.g. --set ") + set_example)
      ->take_all();
  return command;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"boomerang: boomerang flight simulator and launch-condition optimizer"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "boomerang 0.1.0");

  boomerang::cli::SimulateArguments simulate;
  CLI::App* simulate_command =
      AddCommand(app, "simulate", "Fly the throw of a problem file and report the flight", simulate,
                 "Write the trajectory as CSV to this path", "throw.speed=22");
  boomerang::cli::OptimizeArguments optimize;
  CLI::App* optimize_command = AddCommand(
      app, "optimize", "Find how to throw so that the boomerang comes back to the catch point",
      optimize, "Write the best throw's trajectory as CSV to this path",
      "optimize.tolerance=0.001");
  optimize_command->add_option("--seed", optimize.seed,
                               "Seed of the stochastic global algorithms (optimize.seed)");
  optimize_command->add_flag("--quiet", optimize.quiet, "No progress on stderr");
  boomerang::cli::DispersionArguments dispersion;
  CLI::App* dispersion_command = AddCommand(
      app, "dispersion",
      "Scatter the throw (the [dispersion] section) and report how often it comes back", dispersion,
      "Write every sample (throw and outcome) as CSV to this path", "dispersion.samples=200");
  dispersion_command->add_flag("--from-optimum", dispersion.from_optimum,
                               "Optimize first and scatter around the best throw");
  dispersion_command
      ->add_option("--threads", dispersion.threads,
                   "Threads for the samples (default: every core); results do not depend on it")
      ->check(CLI::Range(1, 256));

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
    if (dispersion_command->parsed()) return boomerang::cli::RunDispersionCommand(dispersion);
  } catch (const std::exception& e) {
    std::cerr << "boomerang: error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
