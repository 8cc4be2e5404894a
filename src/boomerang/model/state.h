// The state of the flight: the 13 numbers of the rigid boomerang (model.md §1) and the three
// induced-inflow states of the dynamic inflow model (docs/physics.md §11.2), and named views of
// its parts.
#ifndef BOOMERANG_MODEL_STATE_H_
#define BOOMERANG_MODEL_STATE_H_

#include <Eigen/Core>

namespace boomerang {

inline constexpr int kRigidBodyStateSize = 13;
inline constexpr int kStateSize = 16;

template <typename T>
using StateVector = Eigen::Matrix<T, kStateSize, 1>;

// Layout: position of G in the inertial frame [m], velocity of G in the inertial frame [m/s],
// attitude quaternion (epsilon_1..3, eta) of R_bi, body rate in the body frame [rad/s], then the
// dynamic inflow's uniform induced velocity and its fore-aft and lateral gradients (each [m/s],
// induced_inflow.h; zero and constant unless aerodynamics.inflow = "dynamic").
struct StateIndex {
  static constexpr int kPosition = 0;
  static constexpr int kVelocity = 3;
  static constexpr int kQuaternion = 6;
  static constexpr int kOmega = 10;
  static constexpr int kInflow = 13;
};

template <typename Derived>
auto PositionInertial(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(StateIndex::kPosition);
}
template <typename Derived>
auto PositionInertial(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(StateIndex::kPosition);
}
template <typename Derived>
auto VelocityInertial(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(StateIndex::kVelocity);
}
template <typename Derived>
auto VelocityInertial(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(StateIndex::kVelocity);
}
template <typename Derived>
auto AttitudeQuaternion(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<4>(StateIndex::kQuaternion);
}
template <typename Derived>
auto AttitudeQuaternion(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<4>(StateIndex::kQuaternion);
}
template <typename Derived>
auto OmegaBody(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(StateIndex::kOmega);
}
template <typename Derived>
auto OmegaBody(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(StateIndex::kOmega);
}

template <typename Derived>
auto InflowStates(Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(StateIndex::kInflow);
}
template <typename Derived>
auto InflowStates(const Eigen::MatrixBase<Derived>& x) {
  return x.template segment<3>(StateIndex::kInflow);
}

}  // namespace boomerang

#endif  // BOOMERANG_MODEL_STATE_H_
