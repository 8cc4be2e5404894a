// The equations of motion (model.md §2): Newton's law for G in the inertial frame, Euler's
// equations in the body frame, quaternion kinematics. One templated right-hand side serves
// double (simulation, global search) and ceres::Jet (exact Jacobians for the local stage).
#ifndef BOOMERANG_BOOMERANG_DYNAMICS_H_
#define BOOMERANG_BOOMERANG_DYNAMICS_H_

#include <Eigen/Core>

#include "boomerang/attitude.h"
#include "boomerang/paper_aerodynamics.h"
#include "boomerang/problem.h"
#include "boomerang/state.h"
#include "boomerang/two_wing_geometry.h"

namespace boomerang {

class BoomerangDynamics {
 public:
  // Precondition: the shape is valid (TwoWingGeometry's constructor throws otherwise).
  BoomerangDynamics(const TwoWingShape& shape, const AerodynamicsConfig& aerodynamics,
                    const Environment& environment)
      : geometry_(shape),
        aerodynamics_(geometry_, aerodynamics, environment.air_density),
        gravity_inertial_(0.0, 0.0, -environment.gravity),
        wind_inertial_(environment.WindVelocityInertial()),
        inverse_mass_(1.0 / geometry_.mass()),
        inertia_(geometry_.inertia_body()),
        inverse_inertia_(geometry_.inverse_inertia_body()) {}

  const TwoWingGeometry& geometry() const { return geometry_; }
  const PaperAerodynamics& aerodynamics() const { return aerodynamics_; }
  const Eigen::Vector3d& wind_inertial() const { return wind_inertial_; }

  // dx/dt at state x. Time does not appear: the air is steady.
  template <typename T>
  void operator()(const StateVector<T>& x, StateVector<T>* dxdt) const {
    const Quaternion4<T> q = AttitudeQuaternion(x);
    // [7] is used on Q as it stands, without dividing by |Q|^2. The exact flow keeps |Q| = 1
    // (dQ/dt = 1/2 Omega Q is norm-preserving), and there [7] is exact; the integrator
    // renormalises Q after every step, so only its intermediate stages see |Q|^2 - 1 of order
    // (omega h / 2)^2. Any smooth extension off the unit sphere keeps the methods' orders (the
    // order and conservation tests check it), and this one saves a division on the critical
    // path of every stage: 45 -> 27 ns per evaluation, 1.16 -> 1.00 ms per 5 s flight.
    const Matrix3<T> r_bi = RotationBodyFromInertial<T>(q);
    const Vector3<T> v_inertial = VelocityInertial(x);
    const Vector3<T> omega_body = OmegaBody(x);
    const Vector3<T> v_air_body = r_bi * (v_inertial - wind_inertial_.cast<T>());
    const AerodynamicLoads<T> loads = aerodynamics_.Loads<T>(v_air_body, omega_body);

    PositionInertial(*dxdt) = v_inertial;
    VelocityInertial(*dxdt) =
        r_bi.transpose() * (loads.force_body * T(inverse_mass_)) + gravity_inertial_.cast<T>();
    AttitudeQuaternion(*dxdt) = QuaternionRate<T>(q, omega_body);
    const Vector3<T> angular_momentum_body = inertia_.cast<T>() * omega_body;
    OmegaBody(*dxdt) =
        inverse_inertia_.cast<T>() * (loads.torque_body - omega_body.cross(angular_momentum_body));
  }

  // Kinetic energy [J] and angular momentum about G in the inertial frame [kg m^2/s]: conserved
  // by the torque-free, force-free body, which the tests use.
  double KineticEnergy(const StateVector<double>& x) const;
  Eigen::Vector3d AngularMomentumInertial(const StateVector<double>& x) const;

 private:
  TwoWingGeometry geometry_;
  PaperAerodynamics aerodynamics_;
  Eigen::Vector3d gravity_inertial_;
  Eigen::Vector3d wind_inertial_;
  double inverse_mass_;
  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inverse_inertia_;
};

}  // namespace boomerang

#endif  // BOOMERANG_BOOMERANG_DYNAMICS_H_
