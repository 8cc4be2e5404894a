#include "boomerang/objective/global_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <utility>

#include "boomerang/objective/bounded_residual.h"

namespace boomerang::internal {
namespace {

nlopt::algorithm ToNlopt(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::kDirectL:
      return nlopt::GN_DIRECT_L;
    case GlobalAlgorithm::kCrs2Lm:
      return nlopt::GN_CRS2_LM;
    case GlobalAlgorithm::kIsres:
      return nlopt::GN_ISRES;
    case GlobalAlgorithm::kEsch:
      return nlopt::GN_ESCH;
    case GlobalAlgorithm::kMlslLds:
      return nlopt::G_MLSL_LDS;
    case GlobalAlgorithm::kNone:
      break;
  }
  return nlopt::GN_DIRECT_L;
}

nlopt::algorithm ToNlopt(MlslLocalAlgorithm a) {
  switch (a) {
    case MlslLocalAlgorithm::kBobyqa:
      return nlopt::LN_BOBYQA;
    case MlslLocalAlgorithm::kNelderMead:
      return nlopt::LN_NELDERMEAD;
    case MlslLocalAlgorithm::kSbplx:
      return nlopt::LN_SBPLX;
  }
  return nlopt::LN_BOBYQA;
}

std::string ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval_reached";
    case nlopt::FTOL_REACHED:
      return "ftol_reached";
    case nlopt::XTOL_REACHED:
      return "xtol_reached";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval_reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime_reached";
    case nlopt::FAILURE:
      return "failure";
    case nlopt::INVALID_ARGS:
      return "invalid_args";
    case nlopt::OUT_OF_MEMORY:
      return "out_of_memory";
    case nlopt::ROUNDOFF_LIMITED:
      return "roundoff_limited";
    case nlopt::FORCED_STOP:
      return "forced_stop";
    default:
      break;
  }
  return "unknown";
}

struct SearchContext {
  const ThrowObjective* objective;
  const std::function<bool(double)>* on_evaluation;
  const StopCondition* stop;
  nlopt::opt* opt;
  GlobalSearchResult* result;
  long max_evaluations;
  SharedStopEvaluation* shared;
  double stop_cost;
  bool stop_requested = false;
};

double ObjectiveFunction(unsigned n, const double* x, double* gradient, void* data) {
  (void)gradient;  // derivative-free algorithms only
  auto* ctx = static_cast<SearchContext*>(data);
  GlobalSearchResult& r = *ctx->result;
  // MLSL's local searches do not count against maxeval; guard the budget here as well.
  if (r.evaluations >= ctx->max_evaluations) {
    ctx->opt->force_stop();
    return r.best_cost;
  }
  // Another start has reached the stop value within as many evaluations as this one has made.
  if (ctx->shared != nullptr && r.evaluations >= ctx->shared->evaluations.load()) {
    ctx->opt->force_stop();
    return r.best_cost;
  }
  // The time limit and an interrupt, before each evaluation (a flight in progress checks them
  // too, through the objective's own stop condition).
  if (r.evaluations > 0) {
    if (const StopReason why = ctx->stop->Check(); why != StopReason::kNone) {
      r.stopped_by = why;
      ctx->opt->force_stop();
      return r.best_cost;
    }
  }
  const ObjectiveEvaluation e = ctx->objective->Evaluate(x);
  ++r.evaluations;
  // NLopt has no way to say "cannot evaluate" and misbehaves on non-finite values (NLopt #279,
  // #639); ThrowObjective's penalty keeps every value finite, and this is the last guard.
  const double cost = std::isfinite(e.cost) ? e.cost : std::numeric_limits<double>::max() / 4;
  if (r.best.empty() || cost < r.best_cost) {
    r.best.assign(x, x + n);
    r.best_cost = cost;
    r.best_miss = e.miss_distance;
    r.improvements.push_back({r.evaluations, e.miss_distance, cost, r.best});
  }
  if (ctx->shared != nullptr && cost <= ctx->stop_cost) {
    long current = ctx->shared->evaluations.load();
    while (r.evaluations < current &&
           !ctx->shared->evaluations.compare_exchange_weak(current, r.evaluations)) {
    }
  }
  if (!(*ctx->on_evaluation)(r.best_miss)) {
    ctx->stop_requested = true;
    ctx->opt->force_stop();
  }
  return cost;
}

}  // namespace

GlobalSearchResult RunGlobalSearch(const ThrowObjective& objective, const OptimizerOptions& options,
                                   const std::vector<double>& lower,
                                   const std::vector<double>& upper, std::vector<double> start,
                                   long max_evaluations, const StopCondition& stop,
                                   std::uint64_t seed,
                                   const std::function<bool(double)>& on_evaluation,
                                   SharedStopEvaluation* shared) {
  GlobalSearchResult result;
  const unsigned n = static_cast<unsigned>(lower.size());
  start = ClampIntoBox(std::move(start), lower, upper);
  // No budget or no time left: NLopt would read maxeval 0 as "no limit". The start itself is the
  // start's answer.
  const StopReason stopped_before = stop.Check();
  if (max_evaluations < 1 || stopped_before != StopReason::kNone) {
    result.termination = max_evaluations < 1 ? "maxeval_reached" : "stopped_before_start";
    result.stopped_by = max_evaluations < 1 ? StopReason::kNone : stopped_before;
    result.best = start;
    if (max_evaluations >= 1) {
      const ObjectiveEvaluation e = objective.Evaluate(start.data());
      ++result.evaluations;
      result.best_cost = e.cost;
      result.best_miss = e.miss_distance;
    } else {
      result.best_cost = std::numeric_limits<double>::infinity();
      result.best_miss = std::numeric_limits<double>::infinity();
    }
    return result;
  }
  nlopt::opt opt(ToNlopt(options.global_algorithm), n);
  // The RNG of NLopt's stochastic algorithms is thread-local in NLopt 2.7, so each start seeds
  // its own and starts on other threads do not disturb it.
  // NLopt's Mersenne Twister takes 32 bits of seed: fold the 64 bits so that seeds differing
  // only in their high half give different searches.
  nlopt::srand(static_cast<unsigned long>((seed ^ (seed >> 32)) & 0xffffffffULL));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_maxeval(static_cast<int>(std::min<long>(max_evaluations, 1L << 30)));
  // A miss well inside the tolerance is as good as the global stage needs to get.
  opt.set_stopval(options.StopCost());
  if (options.global_algorithm == GlobalAlgorithm::kMlslLds) {
    nlopt::opt local(ToNlopt(options.mlsl_local_algorithm), n);
    local.set_xtol_rel(1e-6);
    local.set_maxeval(static_cast<int>(std::max<long>(20, max_evaluations / 10)));
    opt.set_local_optimizer(local);
  }
  SearchContext ctx{&objective, &on_evaluation,  &stop,  &opt,
                    &result,    max_evaluations, shared, options.StopCost()};
  opt.set_min_objective(ObjectiveFunction, &ctx);
  double value = 0.0;
  try {
    const nlopt::result outcome = opt.optimize(start, value);
    result.termination = ResultName(outcome);
  } catch (const nlopt::roundoff_limited&) {
    result.termination = "roundoff_limited";
  } catch (const nlopt::forced_stop&) {
    result.termination = "forced_stop";
  } catch (const std::exception& e) {
    // NLopt reports invalid arguments and internal failures by exceptions; they become a
    // termination reason, never a crash.
    result.termination = std::string("failure: ") + e.what();
  }
  if (ctx.stop_requested) {
    result.forced_stop = true;
    result.termination = "forced_stop";
  } else if (result.stopped_by == StopReason::kDeadline) {
    result.termination = "maxtime_reached";
  } else if (result.stopped_by == StopReason::kInterrupt) {
    result.termination = "interrupted";
  } else if (result.termination == "forced_stop" && result.evaluations >= max_evaluations) {
    result.termination = "maxeval_reached";
  } else if (result.termination == "forced_stop" && shared != nullptr &&
             result.evaluations >= shared->evaluations.load()) {
    result.termination = "another_start_returned";
  }
  if (result.best.empty() && result.evaluations < max_evaluations) {
    result.best = start;
    const ObjectiveEvaluation e = objective.Evaluate(start.data());
    ++result.evaluations;
    result.best_cost = e.cost;
    result.best_miss = e.miss_distance;
  } else if (result.best.empty()) {
    result.best = start;
  }
  return result;
}

void TruncateGlobalSearch(long evaluations, GlobalSearchResult* search) {
  if (search->evaluations <= evaluations) return;
  // The improvements made within the first `evaluations`; the first evaluation is always one.
  std::vector<GlobalImprovement>& improvements = search->improvements;
  size_t kept = 0;
  while (kept < improvements.size() && improvements[kept].evaluation <= evaluations) ++kept;
  improvements.resize(kept);
  search->evaluations = evaluations;
  search->termination = "another_start_returned";
  if (kept > 0) {
    search->best = improvements.back().best;
    search->best_cost = improvements.back().cost;
    search->best_miss = improvements.back().miss;
  }
}

}  // namespace boomerang::internal
