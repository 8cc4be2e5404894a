// What every aerodynamic model returns: the resultant force and torque about G, body frame.
#ifndef BOOMERANG_AERO_AERODYNAMIC_LOADS_H_
#define BOOMERANG_AERO_AERODYNAMIC_LOADS_H_

#include "boomerang/model/attitude.h"

namespace boomerang {

template <typename T>
struct AerodynamicLoads {
  Vector3<T> force_body;   // [N]
  Vector3<T> torque_body;  // [N m], about G
};

}  // namespace boomerang

#endif  // BOOMERANG_AERO_AERODYNAMIC_LOADS_H_
