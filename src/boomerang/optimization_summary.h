// What Optimize found (Ceres' Solver::Summary style): the best throw, its flight, why the search
// ended, what it cost, and reports for people.
#ifndef BOOMERANG_OPTIMIZATION_SUMMARY_H_
#define BOOMERANG_OPTIMIZATION_SUMMARY_H_

#include <string>
#include <string_view>
#include <vector>

#include "boomerang/flight_result.h"
#include "boomerang/problem.h"

namespace boomerang {

enum class TerminationType {
  kConverged,      // A throw within tolerance of the catch point that meets every constraint.
  kNoConvergence,  // The budget, the time or the local stage ran out first: the best attempt
                   // is reported with the reason it does not count.
  kForcedStop,     // The progress callback asked to stop.
  kFailure,        // Nothing could be evaluated (every flight failed to integrate).
};
std::string_view ToString(TerminationType type);

// The best miss so far, each time it improved.
struct MissHistoryEntry {
  std::string stage;       // "global" or "local"
  long evaluation = 0;     // Simulations of that stage so far (over all starts)
  double best_miss = 0.0;  // [m]
};

struct OptimizationSummary {
  TerminationType termination_type = TerminationType::kFailure;
  std::string message;  // Why it ended, in words.

  Problem problem;             // The problem with best_throw in its [throw].
  ThrowParameters best_throw;  // SI units and radians.
  FlightResult flight;         // best_throw flown with the problem's own [simulation] settings.
  double miss_distance = 0.0;  // That flight's miss at the return point [m]: the reported miss.
  std::string constraint_violations;  // "" when every constraint holds.

  long global_evaluations = 0;     // Simulations in the global stage (all starts).
  long local_evaluations = 0;      // Residual and Jacobian evaluations in the local stage.
  std::string global_termination;  // NLopt's reason for the best start ("maxeval_reached", ...).
  std::string local_termination;   // Ceres' reason for the chosen candidate.
  std::vector<MissHistoryEntry> history;
  double wall_time_s = 0.0;

  bool IsSolutionUsable() const { return termination_type == TerminationType::kConverged; }
  std::string BriefReport() const;  // One line.
  std::string FullReport() const;   // The throw, the flight and the search, several lines.
};

}  // namespace boomerang

#endif  // BOOMERANG_OPTIMIZATION_SUMMARY_H_
