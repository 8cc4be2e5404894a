// `boomerang fit FILE [--json] [--set KEY=VALUE]... [--quiet]`: estimates the [fit.bounds] keys
// of a problem file from its observed flights ([fit] observed), docs/fit.md.
#ifndef BOOMERANG_CLI_FIT_COMMAND_H_
#define BOOMERANG_CLI_FIT_COMMAND_H_

#include <string>
#include <vector>

#include "boomerang/fit/fit_summary.h"

namespace boomerang::cli {

struct FitArguments {
  std::string problem_file;
  bool json = false;
  std::vector<std::string> overrides;
  bool quiet = false;
};

// Returns the exit status: 0 the fit converged and every fitted flight reached its last
// observation, 1 it did not (the iteration limit, Ctrl-C, a flight that ended early: the
// estimate so far is printed), 2 bad input (the problem file, an observed track, a free key).
int RunFit(const FitArguments& arguments);

// The summary in words, and as the JSON object --json prints.
std::string FitSummaryText(const FitSummary& summary);
std::string FitSummaryJson(const FitSummary& summary);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_FIT_COMMAND_H_
