// ScalarTraits for ceres::Jet: include wherever the simulator is instantiated on Jets, before
// the instantiation, so that every such translation unit sees the same specialisation.
#ifndef BOOMERANG_OBJECTIVE_JET_SCALAR_H_
#define BOOMERANG_OBJECTIVE_JET_SCALAR_H_

#include <ceres/jet.h>

#include "boomerang/core/scalar.h"

namespace boomerang {

template <typename T, int N>
struct ScalarTraits<ceres::Jet<T, N>> {
  static double Value(const ceres::Jet<T, N>& x) { return static_cast<double>(x.a); }
  static bool IsConstant(const ceres::Jet<T, N>& x) { return x.v.isZero(); }
};

}  // namespace boomerang

#endif  // BOOMERANG_OBJECTIVE_JET_SCALAR_H_
