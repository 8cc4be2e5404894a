#include "cli/optimize_command.h"

#include <fmt/format.h>

#include <chrono>
#include <iostream>

#include "boomerang/optimizer.h"
#include "boomerang/problem_file.h"
#include "boomerang/trajectory_csv.h"
#include "cli/atomic_file.h"
#include "cli/flight_json.h"
#include "cli/throw_advice_text.h"

namespace boomerang::cli {

int RunOptimize(const OptimizeArguments& arguments) {
  std::vector<std::string> overrides = arguments.overrides;
  if (arguments.seed) overrides.push_back(fmt::format("optimize.seed={}", *arguments.seed));
  Problem problem;
  std::string error;
  if (!LoadProblemFile(arguments.problem_file, overrides, &problem, &error)) {
    std::cerr << "boomerang: " << error << "\n";
    return 2;
  }
  if (!IsValidForOptimization(problem, &error) || !problem.optimizer.IsValid(&error)) {
    std::cerr << "boomerang: " << arguments.problem_file << ": " << error << "\n";
    return 2;
  }

  OptimizerOptions options = problem.optimizer;
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_print{};
  bool printed = false;
  if (!arguments.quiet) {
    // A line on stderr, rewritten at most ten times a second.
    options.progress = [&](const OptimizationProgress& p) {
      const Clock::time_point now = Clock::now();
      if (now - last_print >= std::chrono::milliseconds(100)) {
        last_print = now;
        printed = true;
        std::cerr << fmt::format(
                         "\r{:<6} stage: {:>6} evaluations, best miss {:>10.4g} m, {:6.2f} s",
                         p.stage, p.evaluations, p.best_miss, p.elapsed_s)
                  << std::flush;
      }
      return true;
    };
  }
  const OptimizationSummary summary = Optimize(problem, options);
  if (printed) std::cerr << "\n";

  if (!arguments.csv_path.empty()) {
    const auto write = [&](std::ostream& out) { WriteTrajectoryCsv(summary.flight, out); };
    if (!WriteFileAtomically(arguments.csv_path, write, &error)) {
      std::cerr << "boomerang: " << error << "\n";
      return 2;
    }
  }
  if (arguments.json) {
    std::cout << OptimizationJson(summary).dump(2) << "\n";
  } else {
    std::cout << ThrowAdviceText(summary);
  }
  return summary.IsSolutionUsable() ? 0 : 1;
}

}  // namespace boomerang::cli
