// `boomerang simulate FILE [--json] [--csv PATH] [--set KEY=VALUE]...`
#ifndef BOOMERANG_CLI_SIMULATE_COMMAND_H_
#define BOOMERANG_CLI_SIMULATE_COMMAND_H_

#include <string>
#include <vector>

namespace boomerang::cli {

struct SimulateArguments {
  std::string problem_file;
  bool json = false;
  std::string csv_path;
  std::vector<std::string> overrides;
};

// Returns the process exit status.
int RunSimulate(const SimulateArguments& arguments);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_SIMULATE_COMMAND_H_
