#include "boomerang/objective/throw_objective.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "boomerang/dispersion/dispersion.h"
#include "boomerang/dispersion/dispersion_sampler.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/model/search_box_rules.h"
#include "boomerang/objective/bounded_residual.h"

namespace boomerang {
namespace {

Problem CheckedProblem(const Problem& problem, const DispersionSpec& dispersion) {
  std::string error;
  if (!IsValid(problem, &error)) throw std::invalid_argument("ThrowObjective: " + error);
  if (problem.optimization.FreeParameterCount() == 0) {
    throw std::invalid_argument("ThrowObjective: no free throw parameter (optimize.bounds)");
  }
  if (const std::optional<internal::SearchBoxViolation> v = internal::CheckSearchBox(problem)) {
    throw std::invalid_argument("ThrowObjective: " + v->message);
  }
  if (problem.objective.robust) {
    std::string why;
    if (!IsValidForDispersion(problem, dispersion, &why)) {
      throw std::invalid_argument("ThrowObjective: robust objective: " + why);
    }
    if (!internal::IsValidRobustSampleCount(problem.objective.robust_samples, &why)) {
      throw std::invalid_argument("ThrowObjective: " + why);
    }
  }
  return problem;
}

}  // namespace

ThrowObjective::ThrowObjective(const Problem& problem, const SimulationOptions& simulation,
                               const DispersionSpec& dispersion)
    : problem_(CheckedProblem(problem, dispersion)),
      dispersion_(dispersion),
      simulation_(simulation),
      dynamics_(problem.boomerang, problem.aerodynamics, problem.environment) {
  for (int i = 0; i < kThrowParameterCount; ++i) {
    const auto& b = problem.optimization.bounds[i];
    if (!b) continue;
    free_.push_back(static_cast<ThrowParameter>(i));
    lower_.push_back(b->lower);
    upper_.push_back(b->upper);
  }
  const OptimizationSpec& spec = problem.optimization;
  nominal_residuals_per_sample_ =
      3 + (problem.objective.catch_speed_weight > 0.0 ? 1 : 0) + ActiveConstraintCount(spec);
  residuals_per_sample_ = nominal_residuals_per_sample_;
  num_residuals_ = residuals_per_sample_;
  if (problem.objective.robust) {
    catch_radius_ = dispersion.catch_radius;
    if (problem.objective.robust_measure == RobustMeasure::kCatchProbability) {
      residuals_per_sample_ = nominal_residuals_per_sample_ - 2;
    }
    const std::uint64_t seed = RobustSampleSeed(dispersion.seed);
    for (int k = 0; k < problem.objective.robust_samples; ++k) {
      const ScatterDraw draw = DrawScatter(dispersion, seed, k);
      sample_errors_.push_back(ThrowError(draw));
      sample_dynamics_.emplace_back(problem.boomerang, problem.aerodynamics,
                                    ScatteredEnvironment(problem.environment, draw));
    }
    num_residuals_ = residuals_per_sample_ * problem.objective.robust_samples;
  }
}

ThrowVector<double> ThrowObjective::FullThrow(const double* free_values) const {
  ThrowVector<double> full = ToThrowVector(problem_.throw_parameters);
  for (size_t k = 0; k < free_.size(); ++k) full[static_cast<int>(free_[k])] = free_values[k];
  return full;
}

std::vector<double> ThrowObjective::FreeValues(const ThrowVector<double>& full) const {
  std::vector<double> values;
  for (ThrowParameter p : free_) values.push_back(full[static_cast<int>(p)]);
  return values;
}

std::vector<double> ThrowObjective::FreeValuesInBox(const ThrowVector<double>& full) const {
  return internal::ClampIntoBox(FreeValues(full), lower_, upper_);
}

ObjectiveEvaluation ThrowObjective::Evaluate(const double* free_values) const {
  ObjectiveEvaluation e;
  e.residuals.assign(num_residuals_, 0.0);
  FlightResult r;
  // The misses themselves: the catch measure's residuals hide them.
  const int num_flights = std::max(1, num_robust_samples());
  std::vector<Vector3<double>> misses(num_flights);
  e.failed = !Residuals<double>(FullThrow(free_values), e.residuals.data(), &r, misses.data());
  double sum = 0.0;
  for (double residual : e.residuals) sum += residual * residual;
  e.cost = 0.5 * sum;
  for (const Vector3<double>& miss : misses) {
    e.mean_squared_miss += miss.squaredNorm() / num_flights;
    if (!sample_errors_.empty()) {
      e.smoothed_catch_probability +=
          (1.0 - SmoothedMissIndicator(miss.squaredNorm(), catch_radius_)) / num_flights;
    }
  }
  e.miss_distance = std::sqrt(e.mean_squared_miss);
  e.end_reason = r.end_reason;
  e.return_kind = r.return_point.kind;
  e.figures = ThrowFiguresOf(r);
  return e;
}

std::string DescribeConstraintViolations(const OptimizationSpec& spec, const ObjectiveEvaluation& e,
                                         double slack) {
  std::string text;
  auto add = [&](const std::string& s) { text += (text.empty() ? "" : "; ") + s; };
  for (const ThrowConstraint& c : kThrowConstraints) {
    const std::optional<double> limit = c.limit(spec);
    if (!limit) continue;
    const double figure = e.figures[static_cast<int>(c.figure)];
    if (c.Violation(figure, *limit) * c.residual_scale > slack) {
      add(fmt::format("{} {:.2f} {} ({} {:.2f} {})", c.wording, figure, c.unit, c.key, *limit,
                      c.unit));
    }
  }
  return text;
}

bool ReturnsAndMeetsConstraints(const OptimizationSpec& spec, const ObjectiveEvaluation& e,
                                double miss_tolerance, double return_tolerance) {
  return !e.failed && e.miss_distance <= miss_tolerance &&
         DescribeConstraintViolations(spec, e, kConstraintSlack * return_tolerance).empty();
}

}  // namespace boomerang
