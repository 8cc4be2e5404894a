// Section polars the library carries, so that a problem needs no file to fly a real boomerang
// section. The text of each is the shipped file under polars/, compiled in at build time, so the
// table the simulator uses and the file a reader inspects cannot differ.
#ifndef BOOMERANG_AERO_BUILTIN_POLARS_H_
#define BOOMERANG_AERO_BUILTIN_POLARS_H_

#include <string_view>

#include "boomerang/model/problem.h"

namespace boomerang {

// polars/azuma2004_fig5.csv: the section of Azuma, Beppu, Ishikawa & Yasuda (2004), Fig. 5, at
// Re = 5.5e4 (C_L, C_D and C_M over +-180 deg), parsed once. aerodynamics.polar = "azuma2004".
const PolarTable& Azuma2004SectionPolar();

namespace internal {
// The file's text, as compiled in.
std::string_view Azuma2004SectionPolarText();
}  // namespace internal

}  // namespace boomerang

#endif  // BOOMERANG_AERO_BUILTIN_POLARS_H_
