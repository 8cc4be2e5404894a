// libFuzzer target: any bytes as a polar table. The parser must return true or false with a
// message, never crash, hang or throw; a table it accepts must be valid for the library and give
// finite coefficients at every angle, including between and exactly at its rows. A refusal's
// message holds no control character of the input (boomerang/core/visible_text.h).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "boomerang/aero/airfoil_polar.h"
#include "boomerang/core/visible_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  boomerang::AirfoilPolarSpec spec;
  spec.kind = boomerang::PolarKind::kTable;
  std::string error;
  if (!boomerang::ParsePolarTable(text, "fuzz.csv", &spec.table, &error)) {
    if (error.empty()) std::abort();  // a refusal must say why
    if (boomerang::internal::WithControlCharactersShown(error) != error) std::abort();
    return 0;
  }
  if (!boomerang::IsValid(spec, &error)) std::abort();  // accepted means usable
  const boomerang::AirfoilPolar polar(spec);
  for (int k = -360; k <= 360; ++k) {
    const double alpha = k * 3.141592653589793 / 360.0;
    const boomerang::SectionCoefficients<double> c = polar.At(std::cos(alpha), std::sin(alpha));
    if (!std::isfinite(c.lift) || !std::isfinite(c.drag) || !std::isfinite(c.moment)) {
      std::abort();
    }
  }
  for (double alpha : spec.table.alpha) {
    const boomerang::SectionCoefficients<double> c = polar.At(std::cos(alpha), std::sin(alpha));
    if (!std::isfinite(c.lift) || c.drag < 0.0) std::abort();
  }
  return 0;
}
