// Locates a sign change of a scalar function on a bracket: the Illinois variant of regula
// falsi, which keeps the bracket (so it cannot escape the step it was given) and converges
// superlinearly on the smooth functions that dense output produces.
#ifndef BOOMERANG_CORE_ROOT_FINDING_H_
#define BOOMERANG_CORE_ROOT_FINDING_H_

#include <cmath>

namespace boomerang {

// Precondition: f(a) = fa and f(b) = fb have opposite signs (or one is zero), a < b.
// Returns t in [a, b] with |f(t)| = 0 or a bracket narrower than abs_tolerance.
template <typename Function>
double FindBracketedRoot(const Function& f, double a, double b, double fa, double fb,
                         double abs_tolerance) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  int side = 0;
  for (int iteration = 0; iteration < 100 && (b - a) > abs_tolerance; ++iteration) {
    double c = (a * fb - b * fa) / (fb - fa);
    // Guard against a secant that lands on the bracket's end through rounding.
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    const double fc = f(c);
    if (fc == 0.0) return c;
    if ((fc > 0.0) == (fb > 0.0)) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;  // Illinois: halve the stale end's value.
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == +1) fb *= 0.5;
      side = +1;
    }
  }
  return std::abs(fa) < std::abs(fb) ? a : b;
}

}  // namespace boomerang

#endif  // BOOMERANG_CORE_ROOT_FINDING_H_
