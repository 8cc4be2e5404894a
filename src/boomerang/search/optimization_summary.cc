#include "boomerang/search/optimization_summary.h"

#include <fmt/format.h>

#include "boomerang/core/enum_names.h"
#include "boomerang/core/units.h"
#include "boomerang/model/throw_parameter_units.h"
#include "boomerang/model/throw_state.h"

namespace boomerang {
namespace {

constexpr internal::EnumNameTable<TerminationType, 5> kTerminationNames = {{
    {TerminationType::kConverged, "converged"},
    {TerminationType::kNoConvergence, "no_convergence"},
    {TerminationType::kForcedStop, "forced_stop"},
    {TerminationType::kInterrupted, "interrupted"},
    {TerminationType::kFailure, "failure"},
}};

}  // namespace

std::string_view ToString(TerminationType type) {
  return internal::NameOf(kTerminationNames, type);
}

std::vector<BoundContact> BoundContacts(const OptimizationSpec& spec, const ThrowParameters& t) {
  std::vector<BoundContact> contacts;
  const ThrowVector<double> v = ToThrowVector(t);
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const std::optional<ParameterBounds>& b = spec.bounds[i];
    if (!b) continue;
    const double margin = 1e-6 * (b->upper - b->lower);
    const auto p = static_cast<ThrowParameter>(i);
    if (v[i] <= b->lower + margin) contacts.push_back({p, false});
    if (v[i] >= b->upper - margin) contacts.push_back({p, true});
  }
  return contacts;
}

std::string OptimizationSummary::BriefReport() const {
  return fmt::format(
      "boomerang optimize: {} after {} global + {} local evaluations in {:.2f} s, "
      "miss {:.3g} m",
      ToString(termination_type), global_evaluations, local_evaluations, wall_time_s,
      miss_distance);
}

std::string OptimizationSummary::FullReport() const {
  const ThrowParameters& t = best_throw;
  std::string s;
  s += "Boomerang optimization report\n";
  s += fmt::format("  termination        {} ({})\n", ToString(termination_type), message);
  s += "Throw (free parameters marked *)\n";
  const ThrowVector<double> v = ToThrowVector(t);
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto p = static_cast<ThrowParameter>(i);
    const FileUnit unit = FileUnitOf(p);
    const double value = v[i] / unit.si_per_unit;
    const bool free = problem.optimization.bounds[i].has_value();
    s += fmt::format("  {:1}{:<17} {:>10.4f} {}\n", free ? "*" : "", ThrowParameterKey(p), value,
                     unit.name);
  }
  s += "Flight (re-simulated with the problem's [simulation] settings)\n";
  s += fmt::format("  miss distance      {:.4g} m at t = {:.3f} s ({})\n", miss_distance,
                   flight.return_point.time, ToString(flight.return_point.kind));
  s += fmt::format("  outbound range     {:.2f} m\n", flight.outbound_range);
  s += fmt::format("  max height         {:.2f} m\n", flight.max_height);
  s += fmt::format("  catch speed        {:.2f} m/s\n", flight.return_point.ground_speed);
  s += fmt::format("  end                {}\n", flight.Message());
  if (!constraint_violations.empty()) {
    s += fmt::format("  constraints        violated: {}\n", constraint_violations);
  }
  s += "Search\n";
  s += fmt::format("  global stage       {} evaluations, {}\n", global_evaluations,
                   global_termination);
  s += fmt::format("  local stage        {} evaluations, {}\n", local_evaluations,
                   local_termination);
  s += fmt::format("  wall time          {:.3f} s\n", wall_time_s);
  if (time_limit_reached) s += "  note               " + TimeLimitNote() + "\n";
  if (const std::string note = ThreadsNote(); !note.empty()) {
    s += "  note               " + note + "\n";
  }
  return s;
}

std::string OptimizationSummary::TimeLimitNote() const {
  if (!time_limit_reached) return "";
  return "the time limit (optimize.max_time_s) ended the search before its own stopping rules "
         "did, so a faster or less busy machine may find another throw; raise max_time_s for an "
         "answer that depends only on the problem and the seed";
}

std::string OptimizationSummary::ThreadsNote() const {
  if (threads_refused == 0) return "";
  return fmt::format(
      "the system would not start {} of the {} threads asked for (num_threads; a memory or "
      "process limit), so the search ran on fewer: the same answer, more slowly",
      threads_refused, threads_asked);
}

}  // namespace boomerang
