#include "boomerang/family/family_members.h"

#include <algorithm>
#include <atomic>

#include "boomerang/core/parallel_for.h"
#include "boomerang/dispersion/dispersion.h"
#include "boomerang/family/miss_sensitivities.h"
#include "boomerang/flight/simulation.h"

namespace boomerang::internal {

void CompleteMembers(const Problem& nominal, const DispersionSpec& dispersion,
                     const FamilyOptions& options, const FamilyLimits& limits,
                     FamilyReporter& reporter, ReturnFamilySummary* summary) {
  std::vector<ReturnFamilyMember>& members = summary->members;
  const int count = static_cast<int>(members.size());
  const bool scatter = dispersion.HasScatter() && options.dispersion_samples > 0;
  DispersionSpec spec = dispersion;
  spec.samples = std::min(spec.samples, options.dispersion_samples);
  // The members run in parallel; a family of fewer members than threads gives each member's
  // sensitivity flights the rest.
  const int threads_per_member = std::max(1, options.num_threads / std::max(count, 1));
  std::atomic<long> done{0}, member_flights{0}, sensitivity_flights{0}, jacobian_flights{0};
  summary->threads_refused = internal::RunParallel(count, options.num_threads, [&](int k) {
    ReturnFamilyMember& m = members[k];
    Problem p = nominal;
    p.throw_parameters = m.throw_parameters;
    FlightRunOptions run;
    run.record_samples = false;
    run.stop = limits.answer;
    m.flight = Simulate(p, run);
    // The member's own flight runs on after a Ctrl-C (its figures are the answer), its
    // sensitivity flights and dispersion stop with it: ten flights or more a member that the
    // user asked not to wait for. Its forgiveness is then unknown (docs/family.md).
    const internal::MissSensitivities sensitivities = internal::ComputeMissSensitivities(
        p, m.flight.return_point.velocity, limits.members, threads_per_member);
    m.forgiveness.sensitivities = sensitivities.sensitivities;
    m.forgiveness.linearized_miss = sensitivities.linearized_miss;
    long flown = 1;
    if (scatter) {
      DispersionOptions d;
      d.num_threads = 1;  // the members run in parallel instead
      d.compute_sensitivity = false;
      d.stop = limits.members;
      d.clock = limits.clock;
      const DispersionResult r = RunDispersion(p, spec, d);
      if (r.HasCatchStatistics()) m.forgiveness.catch_probability = r.catch_probability;
      if (r.HasReturnStatistics()) m.forgiveness.rms_miss = r.rms_miss;
      flown += r.flown_samples;
    }
    member_flights += flown;
    sensitivity_flights += sensitivities.flights;
    jacobian_flights += sensitivities.jacobian_flights;
    reporter.Report(FamilyStage::kMembers, ++done, count, m.curve);
  });
  summary->member_flights += member_flights;
  summary->sensitivity_flights += sensitivity_flights;
  summary->jacobian_flights += jacobian_flights;
}

}  // namespace boomerang::internal
