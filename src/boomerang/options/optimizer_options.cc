#include "boomerang/options/optimizer_options.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <utility>

#include "boomerang/core/enum_names.h"
#include "boomerang/core/integrator_tolerance.h"

namespace boomerang {
namespace {

using internal::EnumNameTable;
using internal::NameOf;
using internal::NamesOf;
using internal::ValueOf;

constexpr EnumNameTable<GlobalAlgorithm, 6> kGlobalNames = {{
    {GlobalAlgorithm::kDirectL, "GN_DIRECT_L"},
    {GlobalAlgorithm::kCrs2Lm, "GN_CRS2_LM"},
    {GlobalAlgorithm::kIsres, "GN_ISRES"},
    {GlobalAlgorithm::kEsch, "GN_ESCH"},
    {GlobalAlgorithm::kMlslLds, "G_MLSL_LDS"},
    {GlobalAlgorithm::kNone, "none"},
}};

constexpr EnumNameTable<MlslLocalAlgorithm, 3> kMlslLocalNames = {{
    {MlslLocalAlgorithm::kBobyqa, "LN_BOBYQA"},
    {MlslLocalAlgorithm::kNelderMead, "LN_NELDERMEAD"},
    {MlslLocalAlgorithm::kSbplx, "LN_SBPLX"},
}};

constexpr EnumNameTable<LocalStage, 2> kLocalStageNames = {{
    {LocalStage::kCeres, "ceres"},
    {LocalStage::kNone, "none"},
}};

constexpr EnumNameTable<OptimizerStage, 5> kOptimizerStageNames = {{
    {OptimizerStage::kGlobal, "global"},
    {OptimizerStage::kLocal, "local"},
    {OptimizerStage::kRobust, "robust"},
    {OptimizerStage::kCatch, "catch"},
    {OptimizerStage::kFamily, "family"},
}};

}  // namespace

std::string_view ToString(OptimizerStage stage) { return NameOf(kOptimizerStageNames, stage); }

std::string_view ToString(GlobalAlgorithm a) { return NameOf(kGlobalNames, a); }
bool StringToGlobalAlgorithm(std::string_view name, GlobalAlgorithm* a) {
  return ValueOf(kGlobalNames, name, a);
}
std::vector<std::string_view> GlobalAlgorithmNames() { return NamesOf(kGlobalNames); }

std::string_view ToString(MlslLocalAlgorithm a) { return NameOf(kMlslLocalNames, a); }
bool StringToMlslLocalAlgorithm(std::string_view name, MlslLocalAlgorithm* a) {
  return ValueOf(kMlslLocalNames, name, a);
}
std::vector<std::string_view> MlslLocalAlgorithmNames() { return NamesOf(kMlslLocalNames); }

std::string_view ToString(LocalStage stage) { return NameOf(kLocalStageNames, stage); }
bool StringToLocalStage(std::string_view name, LocalStage* stage) {
  return ValueOf(kLocalStageNames, name, stage);
}

bool OptimizerOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error != nullptr) *error = std::move(why);
    return false;
  };
  if (max_evaluations < 1)
    return fail(fmt::format("max_evaluations must be >= 1, not {}", max_evaluations));
  if (global_algorithm != GlobalAlgorithm::kNone && max_evaluations < num_starts) {
    return fail(fmt::format(
        "max_evaluations = {} is fewer than num_starts = {}: every global start needs at least "
        "one evaluation; raise max_evaluations or lower num_starts",
        max_evaluations, num_starts));
  }
  if (!(max_time_s > 0.0)) {  // +infinity (no limit) is valid; NaN is not
    return fail(fmt::format("max_time_s must be positive (inf: no limit), not {}", max_time_s));
  }
  if (max_local_iterations < 1) return fail("max_local_iterations must be >= 1");
  if (!(return_tolerance_m > 0.0) || !std::isfinite(return_tolerance_m)) {
    return fail(
        fmt::format("return_tolerance_m must be positive and finite, not {}", return_tolerance_m));
  }
  if (num_starts < 1 || num_starts > 64) return fail("num_starts must be in [1, 64]");
  if (num_threads < 1 || num_threads > 256) return fail("num_threads must be in [1, 256]");
  if (global_stage_integrator_tolerance &&
      !IsValidIntegratorTolerance(*global_stage_integrator_tolerance)) {
    return fail(fmt::format("global_stage_integrator_tolerance = {} must be in [{}, {}]",
                            *global_stage_integrator_tolerance, kMinIntegratorTolerance,
                            kMaxIntegratorTolerance));
  }
  if (!IsValidIntegratorTolerance(local_stage_integrator_tolerance)) {
    return fail(fmt::format("local_stage_integrator_tolerance = {} must be in [{}, {}]",
                            local_stage_integrator_tolerance, kMinIntegratorTolerance,
                            kMaxIntegratorTolerance));
  }
  return true;
}

}  // namespace boomerang
