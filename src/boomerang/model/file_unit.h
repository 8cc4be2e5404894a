// The unit a problem file writes a key in (the one its name ends with: _deg, _rev_per_s, or the
// SI unit itself) and how many SI units (m, m/s, rad, rad/s, kg, ...) one of it is. Reports, CSV
// headers and per-unit sensitivities print values in it, so that they read like the file.
#ifndef BOOMERANG_MODEL_FILE_UNIT_H_
#define BOOMERANG_MODEL_FILE_UNIT_H_

#include <string_view>

namespace boomerang {

struct FileUnit {
  double si_per_unit = 1.0;
  std::string_view name;  // "m", "m/s", "deg", "rev/s"; "" when dimensionless.
};

}  // namespace boomerang

#endif  // BOOMERANG_MODEL_FILE_UNIT_H_
