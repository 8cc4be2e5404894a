#include "boomerang/aero/builtin_polars.h"

#include <stdexcept>
#include <string>

#include "boomerang/aero/airfoil_polar.h"

namespace boomerang {

const PolarTable& Azuma2004SectionPolar() {
  static const PolarTable table = [] {
    PolarTable parsed;
    std::string error;
    // The shipped file is checked by the same reader as a user's; a build from a broken file
    // fails every flight at once rather than flying a wrong section.
    if (!ParsePolarTable(internal::Azuma2004SectionPolarText(), "polars/azuma2004_fig5.csv",
                         &parsed, &error)) {
      throw std::logic_error("the built-in polar does not parse: " + error);
    }
    return parsed;
  }();
  return table;
}

}  // namespace boomerang
