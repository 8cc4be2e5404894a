// What every aerodynamic model returns: the resultant force and torque about G, body frame.
#ifndef BOOMERANG_AERO_AERODYNAMIC_LOADS_H_
#define BOOMERANG_AERO_AERODYNAMIC_LOADS_H_

#include <cmath>

#include "boomerang/model/attitude.h"

namespace boomerang {

template <typename T>
struct AerodynamicLoads {
  Vector3<T> force_body;   // [N]
  Vector3<T> torque_body;  // [N m], about G
};

// What every section's lift and drag coefficients are multiplied by (AerodynamicsConfig's
// lift_scale and drag_scale; the paper model's C_L and C_D too): the calibration knobs of a fit.
// In P, the scalar of the model parameters (double, or a Jet when a fit frees them).
template <typename P>
struct SectionScales {
  P lift = P(1.0);
  P drag = P(1.0);
};

// Finite and at least 0: the scales' valid range (a negative drag would feed energy in).
inline bool AreValidSectionScales(double lift, double drag) {
  return std::isfinite(lift) && lift >= 0.0 && std::isfinite(drag) && drag >= 0.0;
}

}  // namespace boomerang

#endif  // BOOMERANG_AERO_AERODYNAMIC_LOADS_H_
