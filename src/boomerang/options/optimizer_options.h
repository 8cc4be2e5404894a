// How the launch-condition optimizer searches (Ceres' Solver::Options style): every field has a
// default that works for the shipped problems and a comment on its trade-off.
#ifndef BOOMERANG_OPTIONS_OPTIMIZER_OPTIONS_H_
#define BOOMERANG_OPTIONS_OPTIMIZER_OPTIONS_H_

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/core/clock.h"

namespace boomerang {

// NLopt's global algorithms offered for the first stage, by their NLopt names.
enum class GlobalAlgorithm {
  kDirectL,  // GN_DIRECT_L: deterministic, locally biased DIRECT; needs no seed.
  kCrs2Lm,   // GN_CRS2_LM: controlled random search with local mutation.
  kIsres,    // GN_ISRES: improved stochastic ranking evolution strategy.
  kEsch,     // GN_ESCH: evolutionary strategy.
  kMlslLds,  // G_MLSL_LDS: multi-level single linkage on a low-discrepancy sequence, with
             // local searches by local_algorithm.
  kNone,     // No global stage: polish the [throw] values directly.
};
std::string_view ToString(GlobalAlgorithm algorithm);
// False (and *algorithm unchanged) for a name that is not one of GlobalAlgorithmNames().
bool StringToGlobalAlgorithm(std::string_view name, GlobalAlgorithm* algorithm);
std::vector<std::string_view> GlobalAlgorithmNames();

// NLopt local algorithms that G_MLSL_LDS may use for its local searches.
enum class MlslLocalAlgorithm { kBobyqa, kNelderMead, kSbplx };
std::string_view ToString(MlslLocalAlgorithm algorithm);
bool StringToMlslLocalAlgorithm(std::string_view name, MlslLocalAlgorithm* algorithm);
std::vector<std::string_view> MlslLocalAlgorithmNames();

enum class LocalStage {
  kCeres,  // Levenberg-Marquardt on the miss vector with exact (autodiff) Jacobians.
  kNone,   // Report the global stage's best throw as it is.
};
std::string_view ToString(LocalStage stage);
bool StringToLocalStage(std::string_view name, LocalStage* stage);

// The optimizer's stages, in the order they run: the global search, the local polish, the two
// stages of objective.robust (the expected squared miss, then the smoothed catch probability)
// and the choice of a member of the family of returns (objective.prefer).
enum class OptimizerStage { kGlobal, kLocal, kRobust, kCatch, kFamily };
// "global", "local", "robust", "catch", "family": the names of the progress line and the JSON's
// history.
std::string_view ToString(OptimizerStage stage);

// What the optimizer tells an observer while it works (for progress displays).
struct OptimizationProgress {
  OptimizerStage stage = OptimizerStage::kGlobal;
  long evaluations = 0;    // Global: simulations so far (all starts together); local and
                           // robust: Levenberg-Marquardt iterations so far (all candidates).
  double best_miss = 0.0;  // Best miss distance so far [m] (robust: bound on the RMS miss).
  double elapsed_s = 0.0;  // Wall time since Optimize started [s].
};

// The largest seed a problem file or --seed may give: 2^53, below which every integer is exact
// in a double (TOML readers and JSON hand numbers over as doubles).
inline constexpr double kLargestSeed = 9'007'199'254'740'992.0;

struct OptimizerOptions {
  GlobalAlgorithm global_algorithm = GlobalAlgorithm::kDirectL;
  MlslLocalAlgorithm mlsl_local_algorithm = MlslLocalAlgorithm::kBobyqa;
  // Simulations the global stage may spend, over all its starts (at least one per start). More
  // finds narrower basins; each costs about a millisecond on the paper's boomerang.
  long max_evaluations = 1500;
  // Wall-clock limit for the whole optimization [s], on `clock`; +infinity: none. The searches
  // stop at kSearchShareOfTimeLimit of it, and a flight in progress with them; the rest is for
  // judging the candidates and flying the answer, whose flights are cut at the limit itself. A
  // limit that binds makes the answer depend on the machine's speed and load and on num_threads;
  // the budget max_evaluations does not.
  double max_time_s = 60.0;
  // Seeds the stochastic global algorithms (and nothing else): same seed, same answer.
  std::uint64_t seed = 1;
  LocalStage local = LocalStage::kCeres;
  // Levenberg-Marquardt iterations per polished candidate.
  int max_local_iterations = 50;
  // The miss [m] that counts as a return: below it (with every constraint met) the answer is
  // converged and the command exits 0. Both stages stop once they reach StopCost().
  double return_tolerance_m = 0.01;
  // Independent global starts (stochastic algorithms: seeds seed, seed+1, ...; DIRECT: slabs of
  // the box along the first free parameter), each polished by Ceres. They run on up to
  // num_threads threads; the answer does not depend on num_threads, only on num_starts.
  int num_starts = 2;
  int num_threads = 2;
  // Integrator tolerances of the global and the local stage's simulations, looser than the
  // problem's own for speed (a problem asking for a looser one keeps its own); the candidates
  // are judged, and the answer flown, with the problem's [simulation] settings. The local stage
  // (the Jacobians' flights among them) keeps the return point of the shipped blade-element
  // problems' returning throws within 1 mm of a 1e-10 flight; the global stage only ranks
  // throws for the polish, to about a centimetre (docs/performance.md). Unset, the global
  // stage's tolerance depends on the model: the blade elements' loads pulse twice a turn, which
  // keeps dopri5's steps short, so 1e-3 ranks within 3 cm; the paper's and the averaged loads are
  // smooth, steps grow long, and 1e-3 misplaces a return by metres, 1e-5 by a centimetre.
  std::optional<double> global_stage_integrator_tolerance;
  double local_stage_integrator_tolerance = 3e-6;
  static constexpr double kBladeElementGlobalStageIntegratorTolerance = 1e-3;
  static constexpr double kSmoothLoadsGlobalStageIntegratorTolerance = 1e-5;
  // With aerodynamics.model = blade_element: true flies the global stage's throws with the
  // averaged model (large steps, docs/physics.md §10) and keeps the blade elements for the Ceres
  // polish and the final report, which therefore answer for the full model.
  bool averaged_global_stage = false;
  // Record the answer's trajectory (OptimizationSummary::flight.samples) every output_interval.
  bool record_trajectory = true;
  // Called (never concurrently) as the search progresses; may be empty. Returning false stops
  // the optimization (termination type kForcedStop).
  std::function<bool(const OptimizationProgress&)> progress;
  // The time max_time_s is measured on (not owned; nullptr: SteadyClock()). Tests pass a
  // simulated clock, so that a limit binds the same way however loaded the machine is.
  const Clock* clock = nullptr;
  // Not owned; may be null. When it becomes true the search stops as soon as the flights in
  // progress notice (within a few hundred integrator steps), the best throw so far is judged and
  // flown, and the termination type is kInterrupted. The command line raises it on Ctrl-C.
  const std::atomic<bool>* interrupt = nullptr;

  // The share of max_time_s the searches may use; the rest is kept for the answer's flights.
  static constexpr double kSearchShareOfTimeLimit = 0.9;

  // The cost (1/2 |r|^2 of the search's residuals) at which a search stage has found what it
  // needs and stops: a miss of a tenth of return_tolerance_m, with nothing else left in the
  // residuals. The global stage hands it to NLopt as its stop value; the polish ends there
  // instead of converging to the flights' integration noise (a return judged again at the
  // problem's own tolerance misses by the polish's miss plus that noise, under a millimetre:
  // docs/performance.md). An objective whose minimum is not a zero miss (a catch-speed weight,
  // robust samples, a bound or a constraint in the way) never reaches it.
  double StopCost() const {
    const double stop_miss = kStopShareOfReturnTolerance * return_tolerance_m;
    return 0.5 * stop_miss * stop_miss;
  }
  static constexpr double kStopShareOfReturnTolerance = 0.1;

  bool IsValid(std::string* error) const;
};

}  // namespace boomerang

#endif  // BOOMERANG_OPTIONS_OPTIMIZER_OPTIONS_H_
