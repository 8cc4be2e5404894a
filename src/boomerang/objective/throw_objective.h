// The simulator wrapped as a function of the throw (model.md §8): residuals whose sum of squares
// the optimizer drives to zero. One templated code path serves NLopt (double) and Ceres
// (ceres::Jet, exact Jacobians through the integrator and the located return time).
//
// Residuals, in metres:
//   [0, 3)  the miss vector P(t*) - C (its three components, not its norm, which is not
//           differentiable at zero);
//   then    catch_speed_weight * |V(t*)|, when the weight is positive;
//   then    one squared-hinge term per constraint the problem asks for, max(0, violation) *
//           scale, in the order of their table (throw_constraints.h says what each bounds and
//           how its violation is scaled).
// Robust mode (objective.robust, docs/dispersion.md): this block once for each of K common random
// samples of the DispersionSpec's scatter (a fixed set, seeded), scaled by 1/sqrt(K), so that the
// cost is the sample mean of the nominal cost and stays smooth and deterministic. With
// robust_measure = catch_probability the three miss components of each block become one
// residual R sqrt(2 (1 - s)), where R is the catch radius and s = logistic((R^2 - |miss|^2) /
// (2 R w)) is the indicator of |miss| < R smoothed over w = kCatchSmoothingFraction R; the cost
// is then R^2 (1 - the smoothed fraction caught), smooth in the miss everywhere (no norm).
// A flight that cannot be integrated (non-finite state, collapsed step, step budget) gets the
// finite penalty kFailurePenalty in each miss component, so every evaluation is finite.
#ifndef BOOMERANG_OBJECTIVE_THROW_OBJECTIVE_H_
#define BOOMERANG_OBJECTIVE_THROW_OBJECTIVE_H_

#include <cmath>
#include <string>
#include <vector>

#include "boomerang/core/scalar.h"
#include "boomerang/flight/boomerang_dynamics.h"
#include "boomerang/flight/flight_integrator.h"
#include "boomerang/model/problem.h"
#include "boomerang/model/throw_state.h"
#include "boomerang/objective/throw_constraints.h"
#include "boomerang/options/dispersion_spec.h"

namespace boomerang {

inline constexpr double kFailurePenalty = 1e3;  // [m] per miss component
// The width of the smoothed catch indicator as a fraction of the catch radius: a fifth makes
// the indicator go from 0.9 to 0.1 as the miss goes from 0.35 R to 1.37 R (0.5 at R), and gives a
// perfect catch 0.92. Narrower is closer to the step but leaves a sample far from the circle
// without a gradient; wider blurs "caught" into "close".
inline constexpr double kCatchSmoothingFraction = 0.2;

// One evaluation in double, with what a person needs to know about it.
struct ObjectiveEvaluation {
  std::vector<double> residuals;
  double cost = 0.0;               // 1/2 sum of squared residuals (Ceres' convention)
  double miss_distance = 0.0;      // |P(t*) - C| [m]; robust: sqrt(mean_squared_miss)
  double mean_squared_miss = 0.0;  // |P(t*) - C|^2 [m^2]; robust: its mean over the samples
  // Robust mode: the mean over the samples of the smoothed catch indicator s (see the top of this
  // file; a failed flight counts 0), whichever the measure; 0 otherwise.
  double smoothed_catch_probability = 0.0;
  // The flight's figures (robust: those of sample 0).
  FlightEndReason end_reason = FlightEndReason::kReachedMaxTime;
  ReturnKind return_kind = ReturnKind::kEndedFirst;
  bool failed = false;             // The flight could not be integrated: penalty applied.
  ThrowFigures<double> figures{};  // what the constraints bound (throw_constraints.h)
};

// 1 - s for the smoothed catch indicator s = logistic((R^2 - |miss|^2) / (2 R w)),
// w = kCatchSmoothingFraction R: in (0, 1), smooth in the miss everywhere (|miss|^2, not its
// norm); the exponent is at most R / (2 w), so it cannot overflow, and a far miss underflows it
// to 1 with a zero derivative.
template <typename T>
T SmoothedMissIndicator(const T& miss_squared, double catch_radius) {
  using std::exp;
  const double w = kCatchSmoothingFraction * catch_radius;
  const T z = (T(catch_radius * catch_radius) - miss_squared) / T(2.0 * catch_radius * w);
  return T(1.0) / (T(1.0) + exp(z));
}

class ThrowObjective {
 public:
  // Precondition: IsValid(problem) and at least one free parameter with lower < upper; with
  // objective.robust, IsValidForDispersion(problem, dispersion), from which the common samples
  // are drawn (a nominal objective does not read it). Throws std::invalid_argument otherwise.
  // The flights use `simulation` (the optimizer passes a looser tolerance for its global stage).
  ThrowObjective(const Problem& problem, const SimulationOptions& simulation,
                 const DispersionSpec& dispersion = {});

  int num_residuals() const { return num_residuals_; }
  const std::vector<ThrowParameter>& free_parameters() const { return free_; }
  int num_free() const { return static_cast<int>(free_.size()); }
  const Problem& problem() const { return problem_; }
  const DispersionSpec& dispersion() const { return dispersion_; }
  // The bounds of the free parameters, in the order of free_parameters().
  const std::vector<double>& lower_bounds() const { return lower_; }
  const std::vector<double>& upper_bounds() const { return upper_; }

  // The whole throw for given free values (fixed ones from the problem's [throw]).
  ThrowVector<double> FullThrow(const double* free_values) const;
  std::vector<double> FreeValues(const ThrowVector<double>& full) const;
  // The same, each clamped into its bounds: where a search starts from a [throw] outside the box.
  std::vector<double> FreeValuesInBox(const ThrowVector<double>& full) const;

  ObjectiveEvaluation Evaluate(const double* free_values) const;

  // The residuals for a whole throw vector in any scalar type; false if a flight failed (its
  // penalty is then written).
  // `flight` (may be null) receives the flight's summary (in robust mode, robust sample 0's);
  // `misses` (may be null) receives each flight's miss vector P(t*) - C, unscaled (the failure
  // penalty for a failed one): max(1, num_robust_samples()) of them.
  // The call keeps no state, so one objective may serve several threads.
  template <typename T>
  bool Residuals(const ThrowVector<T>& full_throw, T* residuals, FlightResult* flight = nullptr,
                 Vector3<T>* misses = nullptr) const {
    if (sample_errors_.empty()) {
      // The catch point follows the throw's own release height.
      const Vector3<T> catch_point = CatchPointFor<T>(
          problem_.objective, full_throw[static_cast<int>(ThrowParameter::kReleaseHeight)]);
      const bool flew = SampleResiduals<T>(full_throw, dynamics_, catch_point, residuals, flight);
      if (misses != nullptr) *misses = Vector3<T>(residuals[0], residuals[1], residuals[2]);
      return flew;
    }
    // Robust: the residuals of each common random sample, scaled by 1/sqrt(K), so that the cost
    // is the mean over the samples of one sample's cost.
    bool all_flew = true;
    for (int k = 0; k < num_robust_samples(); ++k) {
      T* block = residuals + static_cast<std::size_t>(k) * residuals_per_sample_;
      all_flew = RobustSampleResiduals<T>(full_throw, k, block, k == 0 ? flight : nullptr,
                                          misses == nullptr ? nullptr : misses + k) &&
                 all_flew;
    }
    return all_flew;
  }

  // Robust mode: the residuals_per_sample() residuals of common sample k alone (already scaled
  // by 1/sqrt(K)), so that the local stage can evaluate the samples in parallel. `flight` and
  // `miss` (may be null) as in Residuals.
  template <typename T>
  bool RobustSampleResiduals(const ThrowVector<T>& full_throw, int k, T* residuals,
                             FlightResult* flight = nullptr, Vector3<T>* miss = nullptr) const {
    // The catch point follows the throw's own release height, not a sample's error in it.
    const Vector3<T> catch_point = CatchPointFor<T>(
        problem_.objective, full_throw[static_cast<int>(ThrowParameter::kReleaseHeight)]);
    const double scale = 1.0 / std::sqrt(static_cast<double>(sample_errors_.size()));
    ThrowVector<T> sample_throw = full_throw;
    for (int i = 0; i < kThrowParameterCount; ++i) sample_throw[i] += T(sample_errors_[k][i]);
    // The nominal layout first; the catch measure then folds its three miss components into one.
    T nominal[kMaxResidualsPerSample];
    const bool flew =
        SampleResiduals<T>(sample_throw, sample_dynamics_[k], catch_point, nominal, flight);
    const Vector3<T> sample_miss(nominal[0], nominal[1], nominal[2]);
    if (miss != nullptr) *miss = sample_miss;
    int first = 0;
    if (catch_measure()) {
      using std::sqrt;
      // A failed flight keeps the failure penalty: capped at R sqrt(2) like a far miss, it would
      // cost less than a flight that misses and also breaks a constraint.
      residuals[0] =
          flew ? T(catch_radius_) *
                     sqrt(T(2.0) * SmoothedMissIndicator(sample_miss.squaredNorm(), catch_radius_))
               : T(kFailurePenalty);
      first = 1;
    } else {
      for (int i = 0; i < 3; ++i) residuals[i] = nominal[i];
      first = 3;
    }
    for (int i = 3; i < nominal_residuals_per_sample_; ++i) {
      residuals[first + i - 3] = nominal[i];
    }
    for (int i = 0; i < residuals_per_sample_; ++i) residuals[i] *= T(scale);
    return flew;
  }

  // Robust mode ([objective] robust): the number of common random samples, else 0.
  int num_robust_samples() const { return static_cast<int>(sample_errors_.size()); }
  int residuals_per_sample() const { return residuals_per_sample_; }
  // Robust mode with robust_measure = catch_probability.
  bool catch_measure() const {
    return !sample_errors_.empty() &&
           problem_.objective.robust_measure == RobustMeasure::kCatchProbability;
  }

  // Flights stop (and count as failed) once `stop` says so: a deadline or an interrupt.
  void set_stop_condition(const StopCondition& stop) { stop_ = stop; }

 private:
  // The most residuals of one flight: three miss components, the catch speed and every
  // constraint of the table.
  static constexpr int kMaxResidualsPerSample = 4 + static_cast<int>(kThrowConstraints.size());

  // One flight's residuals (the layout at the top of this file) for a given air.
  template <typename T>
  bool SampleResiduals(const ThrowVector<T>& full_throw, const BoomerangDynamics& dynamics,
                       const Vector3<T>& catch_point, T* residuals, FlightResult* flight) const {
    const StateVector<T> x0 = InitialState<T>(full_throw, problem_.throw_parameters.attitude_zxz,
                                              problem_.boomerang.handedness);
    FlightRunOptions run_options;
    run_options.record_samples = false;
    run_options.stop_at_return = true;
    run_options.stop = stop_;
    FlightIntegrator<T> integrator(dynamics, catch_point, simulation_, run_options);
    const FlightRun<T> run = integrator.Run(x0);
    if (flight != nullptr) *flight = run.result;
    for (int i = 0; i < nominal_residuals_per_sample_; ++i) residuals[i] = T(0);
    if (!run.result.IsPhysical()) {
      for (int i = 0; i < 3; ++i) residuals[i] = T(kFailurePenalty);
      return false;
    }
    for (int i = 0; i < 3; ++i) residuals[i] = run.return_position(i) - catch_point(i);
    int k = 3;
    const OptimizationSpec& spec = problem_.optimization;
    using std::sqrt;
    const T speed_squared = run.return_velocity.squaredNorm();
    // sqrt has an infinite derivative at 0; a catch at rest is a speed of 0 in any direction.
    const T catch_speed = ScalarPart(speed_squared) > 0.0 ? T(sqrt(speed_squared)) : T(0);
    if (problem_.objective.catch_speed_weight > 0.0) {
      residuals[k++] = T(problem_.objective.catch_speed_weight) * catch_speed;
    }
    const auto hinge = [](const T& violation, double scale) {
      return ScalarPart(violation) > 0.0 ? violation * T(scale) : T(0);
    };
    const ThrowFigures<T> figures = ThrowFiguresOf(run, catch_speed);
    for (const ThrowConstraint& c : kThrowConstraints) {
      if (const std::optional<double> limit = c.limit(spec)) {
        residuals[k++] =
            hinge(c.Violation(figures[static_cast<int>(c.figure)], *limit), c.residual_scale);
      }
    }
    return true;
  }

  Problem problem_;
  DispersionSpec dispersion_;
  SimulationOptions simulation_;
  BoomerangDynamics dynamics_;
  std::vector<ThrowParameter> free_;
  std::vector<double> lower_, upper_;
  int nominal_residuals_per_sample_ = 0;  // the layout at the top of this file
  int residuals_per_sample_ = 0;          // robust catch measure: two fewer
  int num_residuals_ = 0;
  double catch_radius_ = 0.0;  // [m] robust mode: dispersion_.catch_radius
  // Robust mode: each common sample's throw error and its air (wind and gust).
  std::vector<ThrowVector<double>> sample_errors_;
  std::vector<BoomerangDynamics> sample_dynamics_;
  StopCondition stop_;
};

// A constraint is met when its residual is within this fraction of the miss tolerance (10 um by
// default): Levenberg-Marquardt puts binding constraints exactly on their limit, where rounding
// alone would otherwise decide.
inline constexpr double kConstraintSlack = 1e-3;

// Why a throw's constraints fail, in words ("" when they all hold), from a double evaluation.
// A constraint counts as violated when its residual (in metres, as above) exceeds `slack`: the
// local stage drives binding constraints onto their limit, where rounding alone decides the side.
std::string DescribeConstraintViolations(const OptimizationSpec& spec,
                                         const ObjectiveEvaluation& evaluation, double slack = 0.0);

// A throw a search may answer with: its flight was integrated, it misses by at most
// `miss_tolerance` [m], and it breaks no constraint by more than kConstraintSlack of
// `return_tolerance` (the miss tolerance the user asked for, which a stricter miss_tolerance may
// be a share of).
bool ReturnsAndMeetsConstraints(const OptimizationSpec& spec, const ObjectiveEvaluation& evaluation,
                                double miss_tolerance, double return_tolerance);

}  // namespace boomerang

#endif  // BOOMERANG_OBJECTIVE_THROW_OBJECTIVE_H_
