// The unit each throw parameter's key is written in (metres, m/s, degrees or rev/s), from the
// throw's rows of the key registry (problem_key_registry.h), for the code that names a parameter
// by its ThrowParameter: reports, CSV headers and per-unit sensitivities read it, so that they
// cannot disagree with the files.
#ifndef BOOMERANG_MODEL_THROW_PARAMETER_UNITS_H_
#define BOOMERANG_MODEL_THROW_PARAMETER_UNITS_H_

#include "boomerang/model/file_unit.h"
#include "boomerang/model/problem.h"
#include "boomerang/model/problem_key_registry.h"

namespace boomerang {

inline const FileUnit& FileUnitOf(ThrowParameter parameter) {
  return ProblemKeyOf(parameter).unit();
}

}  // namespace boomerang

#endif  // BOOMERANG_MODEL_THROW_PARAMETER_UNITS_H_
