// `boomerang family FILE [--json] [--csv PATH] [--plot PATH] [--set KEY=VALUE]... [--seed N]
//  [--quiet]`: every returning throw in [optimize.bounds] (docs/optimizer.md, "The family of
// returns").
#ifndef BOOMERANG_CLI_FAMILY_COMMAND_H_
#define BOOMERANG_CLI_FAMILY_COMMAND_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "boomerang/options/family_options.h"

namespace boomerang::cli {

struct FamilyArguments {
  std::string problem_file;
  bool json = false;
  std::string csv_path;   // one row per member
  std::string plot_path;  // .svg or .png: the family across its parameters and some flights
  std::vector<std::string> overrides;
  std::optional<std::int64_t> seed;  // of the optimizer, when the [throw] does not return
  bool quiet = false;
};

// Starts from the [throw] when it returns (within optimize.tolerance, inside the bounds, every
// constraint met), else from the optimizer's answer. Returns the exit status: 0 a family was
// traced (its members are printed and written); 1 no returning throw to start from, or Ctrl-C
// stopped the work (the members so far are printed and written); 2 bad input or a picture that
// could not be drawn or written.
int RunFamily(const FamilyArguments& arguments);

// One progress line ("family: tracing, 12 members, curve 0, 3.1 s").
std::string FamilyProgressText(const FamilyProgress& progress);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_FAMILY_COMMAND_H_
