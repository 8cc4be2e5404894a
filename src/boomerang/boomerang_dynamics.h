// The equations of motion (model.md §2): Newton's law for G in the inertial frame, Euler's
// equations in the body frame, quaternion kinematics, with the aerodynamics of the chosen model.
// One templated right-hand side serves double (simulation, global search) and ceres::Jet (exact
// Jacobians for the local stage).
//
// The averaged model integrates a different frame: the quaternion is the attitude of the
// non-spinning "disc" frame (z the boomerang's normal, x and y not turning with the spin), the
// loads are the blade-element loads averaged over one revolution, and the disc's normal
// precesses as a gyroscope, d(I_zz r z)/dt = torque (docs/physics.md §10). omega_1 and omega_2
// of its state stay zero: the precession rate follows from the torque and is not a state.
#ifndef BOOMERANG_BOOMERANG_DYNAMICS_H_
#define BOOMERANG_BOOMERANG_DYNAMICS_H_

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "boomerang/attitude.h"
#include "boomerang/averaged_load_table.h"
#include "boomerang/blade_element_aerodynamics.h"
#include "boomerang/paper_aerodynamics.h"
#include "boomerang/planform.h"
#include "boomerang/problem.h"
#include "boomerang/state.h"

namespace boomerang {

// The averaged model's table for these phase-replicated blade elements: built once and shared by
// every BoomerangDynamics of the same boomerang, polar and air density (thread-safe).
std::shared_ptr<const AveragedLoadTable> SharedAveragedLoadTable(
    const BladeElementAerodynamics& averaged_blades, const Planform& planform,
    const AerodynamicsConfig& aerodynamics, double air_density);

class BoomerangDynamics {
 public:
  // Precondition: IsValid(shape, aerodynamics, &error); throws std::invalid_argument otherwise.
  BoomerangDynamics(const BoomerangShape& shape, const AerodynamicsConfig& aerodynamics,
                    const Environment& environment);

  // Why this boomerang cannot fly with this model: an invalid shape or polar, the paper model
  // with another planform or a left-handed boomerang.
  static bool IsValid(const BoomerangShape& shape, const AerodynamicsConfig& aerodynamics,
                      std::string* error);

  AerodynamicModel model() const { return model_; }
  const Planform& planform() const { return planform_; }
  double mass() const { return planform_.mass(); }
  const Eigen::Matrix3d& inertia_body() const { return inertia_; }
  const Environment& environment() const { return environment_; }
  // The blade elements (blade_element and averaged models; null for the paper model).
  const BladeElementAerodynamics* blade_elements() const { return blade_ ? &*blade_ : nullptr; }

  // The air's velocity at height z, inertial frame [m/s].
  template <typename T>
  Vector3<T> WindAt(const T& z) const {
    return environment_.WindVelocityAt<T>(z);
  }

  // The loads at a state, body frame (for the averaged model: disc frame, averaged, at zero
  // precession rate).
  template <typename T>
  AerodynamicLoads<T> Loads(const StateVector<T>& x) const {
    const Matrix3<T> r_bi = RotationBodyFromInertial<T>(AttitudeQuaternion(x));
    return LoadsGivenRotation<T>(x, r_bi);
  }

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
    PositionInertial(*dxdt) = v_inertial;
    if (model_ == AerodynamicModel::kAveraged) {
      AveragedRates<T>(x, r_bi, dxdt);
      return;
    }
    const AerodynamicLoads<T> loads = LoadsGivenRotation<T>(x, r_bi);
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

  // Below this spin rate [rad/s] (1 rev/s) the averaged model's gyroscope has lost its meaning;
  // the precession rate is computed with this spin instead of dividing by a vanishing one.
  static constexpr double kMinAveragedSpin = 6.283185307179586;

 private:
  // The averaged model's rates (docs/physics.md §10.4). The disc precesses as a gyroscope,
  // I_zz r (q, -p) = (M_x, M_y), and the torque itself depends on the precession rate (p, q):
  // the arms sweep up and down through the air as the disc turns, which damps the precession and
  // makes the boomerang lie down. The table gives the loads at (p, q) = 0 and their derivatives
  // in (p, q); the 2 x 2 linear system then gives the consistent (p, q).
  template <typename T>
  void AveragedRates(const StateVector<T>& x, const Matrix3<T>& r_bi, StateVector<T>* dxdt) const {
    const Vector3<T> wind = environment_.WindVelocityAt<T>(PositionInertial(x)(2));
    const Vector3<T> v_air_disc = r_bi * (VelocityInertial(x) - wind);
    const T& spin = OmegaBody(x)(2);
    const LinearizedAveragedLoads<T> l = averaged_table_->Lookup<T>(v_air_disc, spin);
    // Held at kMinAveragedSpin in the boomerang's own spin direction, so that the rates stay
    // continuous even if the spin runs down to zero.
    const double sign = planform_.spin_sign();
    const T limited =
        sign * ScalarPart(spin) >= kMinAveragedSpin ? spin : T(sign * kMinAveragedSpin);
    // The spin angular momentum I_zz r. Exact for a rotor whose in-plane moments are equal
    // (tri_blade, cross); a two-blade boomerang with I_1 != I_2 also wobbles at twice the spin,
    // which an average over the spin cannot represent (docs/physics.md §10.4, validation.md).
    const T h = T(inertia_(2, 2)) * limited;
    // h p = -M_y(p, q), h q = M_x(p, q) with M = M0 + M_p p + M_q q.
    const T a11 = h + l.torque_p(1), a12 = l.torque_q(1), b1 = -l.at_rest.torque_body(1);
    const T a21 = -l.torque_p(0), a22 = h - l.torque_q(0), b2 = l.at_rest.torque_body(0);
    const T inverse_determinant = T(1) / (a11 * a22 - a12 * a21);
    const T p = (b1 * a22 - a12 * b2) * inverse_determinant;
    const T q = (a11 * b2 - a21 * b1) * inverse_determinant;
    const Vector3<T> force = l.at_rest.force_body + l.force_p * p + l.force_q * q;
    const Vector3<T> torque = l.at_rest.torque_body + l.torque_p * p + l.torque_q * q;

    VelocityInertial(*dxdt) =
        r_bi.transpose() * (force * T(inverse_mass_)) + gravity_inertial_.cast<T>();
    AttitudeQuaternion(*dxdt) = QuaternionRate<T>(AttitudeQuaternion(x), Vector3<T>(p, q, T(0)));
    OmegaBody(*dxdt) = Vector3<T>(T(0), T(0), torque(2) * T(1.0 / inertia_(2, 2)));
  }

  template <typename T>
  AerodynamicLoads<T> LoadsGivenRotation(const StateVector<T>& x, const Matrix3<T>& r_bi) const {
    const Vector3<T> wind = environment_.WindVelocityAt<T>(PositionInertial(x)(2));
    const Vector3<T> v_air_body = r_bi * (VelocityInertial(x) - wind);
    const Vector3<T> omega_body = OmegaBody(x);
    switch (model_) {
      case AerodynamicModel::kPaper:
        return paper_->Loads<T>(v_air_body, omega_body);
      case AerodynamicModel::kBladeElement:
        return blade_->Loads<T>(v_air_body, omega_body);
      case AerodynamicModel::kAveraged:
        // The disc frame does not spin; the arms sweep past at omega_3 alone. (The flight
        // integrates these plus their change with the precession rate, AveragedRates.)
        return averaged_table_->Lookup<T>(v_air_body, omega_body(2)).at_rest;
    }
    return {Vector3<T>::Zero(), Vector3<T>::Zero()};
  }

  AerodynamicModel model_;
  Planform planform_;
  Environment environment_;
  std::optional<PaperAerodynamics> paper_;
  std::optional<BladeElementAerodynamics> blade_;  // averaged: the phase copies
  // Shared between the dynamics of one boomerang in one air (a dispersion's samples, a robust
  // objective's): the table depends on neither the wind nor the throw (docs/physics.md §10.4).
  std::shared_ptr<const AveragedLoadTable> averaged_table_;
  Eigen::Vector3d gravity_inertial_;
  double inverse_mass_;
  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inverse_inertia_;
};

}  // namespace boomerang

#endif  // BOOMERANG_BOOMERANG_DYNAMICS_H_
