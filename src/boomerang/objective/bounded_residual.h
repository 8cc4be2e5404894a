// A least-squares residual on a box, as the polish sees it (bounded_residual_polish.h): the
// throw's objective is one (local_polish.cc), and a fit of model parameters to measured flights
// would be another. Internal.
//
// A type R is a BoundedResidual when, for a const R& r,
//   r.num_free()                      the number of free values x (the parameter block);
//   r.lower_bounds(), r.upper_bounds()  the box, one entry per free value;
//   r.num_blocks()                    how many residual blocks the polish hands to Ceres (blocks
//                                     are evaluated on several threads: a robust objective's
//                                     samples are its blocks);
//   r.block_size(b)                   the residuals of block b, or of all of them for
//                                     b = kAllResidualBlocks;
//   r.Residuals<T>(b, x, out)         block b's residuals (all for kAllResidualBlocks) at x, in
//                                     double and in ceres::Jet; false when they hold a penalty
//                                     (a failed evaluation), which must still be finite.
#ifndef BOOMERANG_OBJECTIVE_BOUNDED_RESIDUAL_H_
#define BOOMERANG_OBJECTIVE_BOUNDED_RESIDUAL_H_

#include <algorithm>
#include <concepts>
#include <string>
#include <vector>

#include "boomerang/core/stop_condition.h"

namespace boomerang::internal {

inline constexpr int kAllResidualBlocks = -1;

template <typename R>
concept BoundedResidual = requires(const R& r, int block, const double* x, double* out) {
  { r.num_free() } -> std::convertible_to<int>;
  { r.lower_bounds() } -> std::convertible_to<const std::vector<double>&>;
  { r.upper_bounds() } -> std::convertible_to<const std::vector<double>&>;
  { r.num_blocks() } -> std::convertible_to<int>;
  { r.block_size(block) } -> std::convertible_to<int>;
  { r.template Residuals<double>(block, x, out) } -> std::same_as<bool>;
};

// `values` moved to the nearest point of the box [lower, upper]: where every search starts from
// a start outside its bounds.
inline std::vector<double> ClampIntoBox(std::vector<double> values,
                                        const std::vector<double>& lower,
                                        const std::vector<double>& upper) {
  for (size_t i = 0; i < values.size(); ++i) values[i] = std::clamp(values[i], lower[i], upper[i]);
  return values;
}

struct LocalPolishResult {
  std::vector<double> best;  // Free parameter values after the polish.
  double cost = 0.0;
  long evaluations = 0;            // Residual plus Jacobian evaluations.
  std::string termination;         // Ceres' summary message.
  bool usable = false;             // Ceres' IsSolutionUsable().
  bool converged = false;          // Ceres' termination was CONVERGENCE (a tolerance reached)
  bool forced_stop = false;        // on_iteration asked to stop
  bool reached_stop_cost = false;  // ended at the cost asked for (stop_cost)
  // What `stop` ended it with (kNone: Ceres' own stopping rules did).
  StopReason stopped_by = StopReason::kNone;
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_OBJECTIVE_BOUNDED_RESIDUAL_H_
