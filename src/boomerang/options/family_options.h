// How the family of exact returns is traced (TraceReturnFamily, return_family.h), in the style of
// OptimizerOptions: every field has a default that works for the shipped problems and a comment on
// its trade-off; and which member `optimize` reports when told to choose (objective.prefer).
#ifndef BOOMERANG_OPTIONS_FAMILY_OPTIONS_H_
#define BOOMERANG_OPTIONS_FAMILY_OPTIONS_H_

#include <atomic>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/core/clock.h"
#include "boomerang/core/units.h"

namespace boomerang {

// Which returning throw `optimize` reports (objective.prefer; docs/optimizer.md defines each).
enum class FamilyPreference {
  kFirstFound,     // the search's own answer; no family is traced
  kMostForgiving,  // the highest catch probability under [dispersion] (with scatter), else the
                   // least linearised miss per unit error of the free parameters
  kGentlestCatch,  // the lowest ground speed at the return point
  kTypicalThrow,   // the nearest to the throwers' rules (TypicalThrowDistance, family_choice.h)
};
// "first_found", "most_forgiving", "gentlest_catch", "typical_throw", and back.
std::string_view ToString(FamilyPreference preference);
bool StringToFamilyPreference(std::string_view name, FamilyPreference* preference);
std::vector<std::string_view> FamilyPreferenceNames();

// The tracer's two stages: the continuation along the curves, then re-flying each member and
// scattering it under [dispersion].
enum class FamilyStage { kTrace, kMembers };
std::string_view ToString(FamilyStage stage);  // "trace", "members"

// What the tracer tells an observer while it works.
struct FamilyProgress {
  FamilyStage stage = FamilyStage::kTrace;
  long members = 0;        // members traced so far (trace), or members finished (members)
  long total = 0;          // members: how many there are; trace: max_members
  int curve = 0;           // trace: the curve being traced (0 through the start)
  double elapsed_s = 0.0;  // since TraceReturnFamily started [s]
};

struct FamilyOptions {
  // Continuation steps, in box units: each free parameter scaled to [0, 1] over its
  // [optimize.bounds], so that a step of 0.02 moves a fiftieth of the box whatever the units. The
  // step grows after easy corrections up to max_step and halves after failed ones; below
  // min_step the curve ends (docs/optimizer.md).
  double initial_step = 0.02;
  double min_step = 1e-4;
  double max_step = 0.05;
  // The largest angle between the tangents of successive members [rad]: smaller follows tight
  // bends more closely (and costs more members); it also keeps the corrector on its branch.
  double max_turn = DegreesToRadians(15.0);
  // Members over all curves, the start included; the tracing stops when it is reached.
  int max_members = 200;
  // Four or more free parameters: besides the curve through the start, one curve for each
  // combination of mesh_values values of every free parameter beyond the three traced, centred
  // on the start's and mesh_spacing of its bounds apart (3 and 0.1: the start's value and +-10 %
  // of the bounds; 1: the start's curve alone). Values outside the bounds are left out.
  int mesh_values = 3;
  double mesh_spacing = 0.1;
  // The catch probability of each member is estimated from min(dispersion.samples,
  // dispersion_samples) scattered throws (common random numbers: every member sees the same
  // draws) when the problem has scatter; 0: no dispersion, only the linearised sensitivities.
  // 200 samples give a standard error of at most 3.5 percentage points.
  int dispersion_samples = 200;
  // The miss [m] that counts as a return (the command line passes optimize.tolerance): the
  // corrector puts every member within kCorrectorShareOfReturnTolerance of it.
  double return_tolerance_m = 0.01;
  // Wall-clock limit [s] on `clock` (+infinity: none): tracing stops at
  // kTraceShareOfTimeLimit of it, the members' flights and dispersions are cut at the limit.
  double max_time_s = 300.0;
  int num_threads = 2;  // the two directions of a curve, then the members; results do not
                        // depend on it
  // Called (never concurrently); may be empty. Returning false stops (kForcedStop).
  std::function<bool(const FamilyProgress&)> progress;
  const Clock* clock = nullptr;                  // not owned; nullptr: SteadyClock()
  const std::atomic<bool>* interrupt = nullptr;  // not owned; may be null (kInterrupted)

  static constexpr double kCorrectorShareOfReturnTolerance = 0.1;
  static constexpr double kTraceShareOfTimeLimit = 0.9;

  bool IsValid(std::string* error) const;
};

}  // namespace boomerang

#endif  // BOOMERANG_OPTIONS_FAMILY_OPTIONS_H_
