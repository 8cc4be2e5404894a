#include "boomerang/model/problem.h"

#include <cmath>

#include "boomerang/core/enum_names.h"

namespace boomerang {
namespace {

constexpr internal::EnumNameTable<PolarKind, 5> kPolarKindNames = {{
    {PolarKind::kAzuma2004, "azuma2004"},
    {PolarKind::kHess, "hess"},
    {PolarKind::kFlatPlate, "flat_plate"},
    {PolarKind::kConstant, "constant"},
    {PolarKind::kTable, "table"},
}};

constexpr internal::EnumNameTable<InflowModel, 3> kInflowModelNames = {{
    {InflowModel::kNone, "none"},
    {InflowModel::kUniform, "uniform"},
    {InflowModel::kDynamic, "dynamic"},
}};

}  // namespace

std::string_view ToString(PolarKind kind) { return internal::NameOf(kPolarKindNames, kind); }
bool StringToPolarKind(std::string_view name, PolarKind* kind) {
  return internal::ValueOf(kPolarKindNames, name, kind);
}
std::vector<std::string_view> PolarKindNames() { return internal::NamesOf(kPolarKindNames); }

std::string_view ToString(InflowModel model) { return internal::NameOf(kInflowModelNames, model); }
bool StringToInflowModel(std::string_view name, InflowModel* model) {
  return internal::ValueOf(kInflowModelNames, name, model);
}
std::vector<std::string_view> InflowModelNames() { return internal::NamesOf(kInflowModelNames); }

Eigen::Vector3d Environment::MeanWindInertial() const {
  return -wind_speed * Eigen::Vector3d(std::cos(wind_from), std::sin(wind_from), 0.0);
}

Eigen::Vector3d Environment::WindVelocityInertial() const {
  return MeanWindInertial() + gust_inertial;
}

int OptimizationSpec::FreeParameterCount() const {
  int count = 0;
  for (const auto& b : bounds) count += b.has_value() ? 1 : 0;
  return count;
}

Eigen::Vector3d Problem::CatchPoint() const {
  return CatchPointFor(objective, throw_parameters.release_height);
}

std::string_view ToString(RobustMeasure measure) {
  return measure == RobustMeasure::kCatchProbability ? "catch_probability" : "mean_squared_miss";
}

}  // namespace boomerang
