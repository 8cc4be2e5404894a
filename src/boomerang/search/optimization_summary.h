// What Optimize found (Ceres' Solver::Summary style): the best throw, its flight, why the search
// ended, what it cost, and reports for people.
#ifndef BOOMERANG_SEARCH_OPTIMIZATION_SUMMARY_H_
#define BOOMERANG_SEARCH_OPTIMIZATION_SUMMARY_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/dispersion/dispersion.h"
#include "boomerang/family/family_summary.h"
#include "boomerang/flight/flight_result.h"
#include "boomerang/model/problem.h"
#include "boomerang/options/family_options.h"
#include "boomerang/options/optimizer_options.h"

namespace boomerang {

enum class TerminationType {
  kConverged,      // A throw within tolerance of the catch point that meets every constraint.
  kNoConvergence,  // The budget, the time or the local stage ran out first: the best attempt
                   // is reported with the reason it does not count.
  kForcedStop,     // The progress callback asked to stop.
  kInterrupted,    // OptimizerOptions::interrupt was raised (Ctrl-C): the best throw so far.
  kFailure,        // Nothing could be evaluated (every flight failed to integrate).
};
std::string_view ToString(TerminationType type);

// The best miss so far, each time it improved.
struct MissHistoryEntry {
  OptimizerStage stage = OptimizerStage::kGlobal;  // kGlobal or kLocal
  long evaluation = 0;     // Simulations of that stage so far (over all starts)
  double best_miss = 0.0;  // [m]
};

// The robust stage (objective.robust): the nominal answer polished on the expected squared miss
// over the common random samples (then, with robust_measure = catch_probability, on the smoothed
// fraction caught), and both throws judged on the same, larger sample set of the [dispersion]
// section.
struct RobustOptimum {
  RobustMeasure measure = RobustMeasure::kMeanSquaredMiss;
  ThrowParameters robust_throw;  // SI units and radians
  FlightResult flight;           // robust_throw flown exactly (problem's [simulation] settings)
  double miss_distance = 0.0;    // that flight's miss [m]
  // The [optimize] constraints the robust throw, thrown exactly, breaks ("" when none).
  std::string constraint_violations;
  int common_samples = 0;  // K, the samples the robust throw was fitted to
  // Over the K common samples, whichever the measure: the mean squared miss [m^2] (the objective
  // of robust_measure = mean_squared_miss) and the smoothed fraction caught (throw_objective.h;
  // the objective of robust_measure = catch_probability, with the constraint terms).
  double nominal_mean_squared_miss = 0.0;
  double robust_mean_squared_miss = 0.0;
  double nominal_smoothed_catch_probability = 0.0;
  double robust_smoothed_catch_probability = 0.0;
  // On the [dispersion] samples (seed dispersion.seed, a stream apart from the K common ones),
  // caught within catch_radius.
  double catch_radius = 0.0;  // [m] the DispersionSpec's
  ProportionEstimate nominal_catch_probability;
  ProportionEstimate robust_catch_probability;
  // [m] over the scattered throws that could be used; unknown (nullopt) when none could (the
  // time limit or an interrupt came first), as the proportions above then have trials = 0.
  std::optional<double> nominal_rms_miss;
  std::optional<double> robust_rms_miss;
  long evaluations = 0;     // Residual plus Jacobian evaluations of the robust stage
  std::string termination;  // Ceres' message
  // A time limit (max_time_s, or simulation.max_wall_time_s for the robust throw's flight) or
  // the interrupt cut the polish, the robust throw's flight or the comparison short.
  bool time_limit_reached = false;
  bool interrupted = false;
  int threads_refused = 0;  // by the system, in the comparison's dispersions (see below)
};

// objective.prefer other than first_found: the family of returns through the search's answer,
// traced with the FamilyOptions handed to Optimize, and the member chosen from it by the preference
// (family_choice.h). OptimizationSummary's best_throw, flight and miss_distance are the chosen
// member's.
struct FamilyChoice {
  FamilyPreference prefer = FamilyPreference::kFirstFound;
  ThrowParameters first_found;     // the search's own answer (SI units, radians)
  std::string first_found_figure;  // what the preference measures there, in words
  std::string chosen_figure;       // and at the chosen member
  bool changed = false;            // the chosen member is not the search's answer
  long members = 0;                // in the traced family
  FamilyTermination family_termination = FamilyTermination::kNoStart;
  std::string family_message;
  long flights = 0;  // every flight of the family (the sum of ReturnFamilySummary's four counts)
  double wall_time_s = 0.0;
};

// A free throw parameter that sits on one of its [optimize.bounds]: the search was held there, so
// a wider range might give another (better) answer.
struct BoundContact {
  ThrowParameter parameter = ThrowParameter::kSpeed;
  bool upper = false;  // the upper bound, else the lower one
};
// The free parameters of `t` within a millionth of their range of a bound, in ThrowParameter
// order.
std::vector<BoundContact> BoundContacts(const OptimizationSpec& spec, const ThrowParameters& t);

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
  // OptimizerOptions::num_threads, and the most threads a parallel loop of the search asked
  // for and the system would not start (a memory or process limit): the search then ran on the
  // others, with the same answer (ThreadsNote says so).
  int threads_asked = 0;
  int threads_refused = 0;
  // max_time_s ended the global or the local stage before its own stopping rule did: the answer
  // then depends on the machine's speed and load, not only on the problem and the seed.
  bool time_limit_reached = false;
  // With objective.robust: the robust throw beside the nominal one above (best_throw, flight and
  // miss_distance stay the nominal answer, which decides termination_type; the command line
  // presents the robust throw first, as the answer asked for).
  std::optional<RobustOptimum> robust;
  // With objective.prefer other than first_found: how the answer was chosen from the family.
  std::optional<FamilyChoice> family;

  // True when the answer comes back within the tolerance. (Ceres' IsSolutionUsable() means a
  // usable best-so-far; here a best throw that misses is reported but does not count.)
  bool IsConverged() const { return termination_type == TerminationType::kConverged; }
  // "" or, when time_limit_reached, one sentence saying what it means for the answer.
  std::string TimeLimitNote() const;
  // "" or, when threads_refused > 0, one sentence saying so.
  std::string ThreadsNote() const;
  std::string BriefReport() const;  // One line.
  std::string FullReport() const;   // The throw, the flight and the search, several lines.
};

}  // namespace boomerang

#endif  // BOOMERANG_SEARCH_OPTIMIZATION_SUMMARY_H_
