// `boomerang optimize FILE [--json] [--csv PATH] [--plot PATH] [--report PATH]
//  [--set KEY=VALUE]... [--seed N] [--quiet]`
#ifndef BOOMERANG_CLI_OPTIMIZE_COMMAND_H_
#define BOOMERANG_CLI_OPTIMIZE_COMMAND_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "boomerang/io/problem_file.h"
#include "boomerang/options/optimizer_options.h"
#include "boomerang/search/optimization_summary.h"

namespace boomerang::cli {

struct OptimizeArguments {
  std::string problem_file;
  bool json = false;
  std::string csv_path;
  std::string plot_path;    // .svg or .png: the best throw's flight and the search's progress
  std::string report_path;  // .html
  // Time between the samples the pictures draw [s]; 0 draws every recorded sample.
  double plot_interval_s = 0.02;
  std::vector<std::string> overrides;
  std::optional<std::int64_t> seed;  // signed, so that -1 is an error, not 2^64 - 1
  bool quiet = false;
};

// Returns the exit status: 0 a returning throw was found, 1 none was (or Ctrl-C stopped the
// search: the best throw so far is printed), 2 bad input or a picture that could not be drawn or
// written (the answer is printed all the same).
int RunOptimize(const OptimizeArguments& arguments);

// One progress line of the search ("global stage:    312 evaluations, best miss ...").
std::string OptimizationProgressText(const OptimizationProgress& progress);

// The search another command starts from (dispersion --from-optimum, family): Optimize of
// file.problem with the file's settings, no trajectory recorded, Ctrl-C as the interrupt, its
// progress on stderr as "optimum: ..." unless quiet.
OptimizationSummary OptimizeForAnotherCommand(const ProblemFile& file, bool quiet);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_OPTIMIZE_COMMAND_H_
