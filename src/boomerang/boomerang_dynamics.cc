#include "boomerang/boomerang_dynamics.h"

namespace boomerang {

double BoomerangDynamics::KineticEnergy(const StateVector<double>& x) const {
  const Eigen::Vector3d v = VelocityInertial(x);
  const Eigen::Vector3d w = OmegaBody(x);
  return 0.5 * geometry_.mass() * v.squaredNorm() + 0.5 * w.dot(inertia_ * w);
}

Eigen::Vector3d BoomerangDynamics::AngularMomentumInertial(const StateVector<double>& x) const {
  const Quaternion4<double> q = AttitudeQuaternion(x);
  const Eigen::Matrix3d r_bi = RotationBodyFromInertial<double>(q / q.norm());
  const Eigen::Vector3d w = OmegaBody(x);
  return r_bi.transpose() * (inertia_ * w);
}

}  // namespace boomerang
