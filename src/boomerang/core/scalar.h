// Scalar-type helpers that let one templated code path serve both double and ceres::Jet.
//
// Decisions that must not depend on derivatives (branch selection, step-size control, event
// location) look at the scalar part only. ScalarTraits is a class template rather than an
// overload set so that the Jet specialisation, which lives where Ceres is included, is found
// whatever the order of inclusion (two-phase lookup would miss a later overload).
#ifndef BOOMERANG_CORE_SCALAR_H_
#define BOOMERANG_CORE_SCALAR_H_

namespace boomerang {

// Primary template: any Jet-like type with a scalar member `a` (ceres::Jet's layout).
template <typename T>
struct ScalarTraits {
  static double Value(const T& x) { return static_cast<double>(x.a); }
  static bool IsConstant(const T& x) { return x.v.isZero(); }
};

template <>
struct ScalarTraits<double> {
  static double Value(double x) { return x; }
  static bool IsConstant(double) { return true; }
};

template <typename T>
double ScalarPart(const T& x) {
  return ScalarTraits<T>::Value(x);
}

// Whether x carries no derivative (always, for a double): work that only forms derivatives may
// be skipped.
template <typename T>
bool IsConstant(const T& x) {
  return ScalarTraits<T>::IsConstant(x);
}

}  // namespace boomerang

#endif  // BOOMERANG_CORE_SCALAR_H_
