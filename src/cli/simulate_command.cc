#include "cli/simulate_command.h"

#include <iostream>

#include "boomerang/problem_file.h"
#include "boomerang/simulation.h"
#include "boomerang/trajectory_csv.h"
#include "cli/atomic_file.h"
#include "cli/flight_json.h"
#include "cli/flight_summary_text.h"

namespace boomerang::cli {

int RunSimulate(const SimulateArguments& arguments) {
  Problem problem;
  std::string error;
  if (!LoadProblemFile(arguments.problem_file, arguments.overrides, &problem, &error)) {
    std::cerr << "boomerang: " << error << "\n";
    return 2;
  }
  if (!IsValid(problem, &error)) {
    std::cerr << "boomerang: " << arguments.problem_file << ": " << error << "\n";
    return 2;
  }
  const FlightResult flight = Simulate(problem);
  if (!arguments.csv_path.empty()) {
    const auto write = [&](std::ostream& out) { WriteTrajectoryCsv(flight, out); };
    if (!WriteFileAtomically(arguments.csv_path, write, &error)) {
      std::cerr << "boomerang: " << error << "\n";
      return 2;
    }
  }
  if (arguments.json) {
    std::cout << FlightSummaryJson(problem, flight).dump(2) << "\n";
  } else {
    std::cout << FlightSummaryText(problem, flight);
  }
  return 0;
}

}  // namespace boomerang::cli
