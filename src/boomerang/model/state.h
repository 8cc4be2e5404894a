// The state of the flight: the 13 numbers of the rigid boomerang (model.md §1) and the three
// induced-inflow states of the dynamic inflow model (docs/physics.md §11.2), named views of its
// parts, and the blocks a model declares its state in (StateBlock), so that a model with states
// of its own (a dynamic-stall model's per-station states) appends a block instead of changing
// this layout.
#ifndef BOOMERANG_MODEL_STATE_H_
#define BOOMERANG_MODEL_STATE_H_

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <stdexcept>

namespace boomerang {

inline constexpr int kRigidBodyStateSize = 13;
inline constexpr int kInflowStateSize = 3;
// The built-in models' state: the rigid body's and the inflow's blocks (kBuiltInStateBlocks).
inline constexpr int kStateSize = kRigidBodyStateSize + kInflowStateSize;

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

// One block of a model's state, as the model declares it: its name, its size, and its error
// scale, the magnitude (in the block's own units) below which the adaptive stepper measures the
// block's local error absolutely: component i's error is scaled by tolerance * (error_scale +
// |x_i|). The rigid body's and the inflow's scale is 1 (1 m, 1 m/s, a unit quaternion, 1 rad/s);
// a block of small quantities (a lagged lift coefficient, a separation point in [0, 1]) may ask
// for a smaller one, a block of large ones for a larger.
struct StateBlock {
  const char* name;
  int size;
  double error_scale;
};

// The blocks every model's state begins with, in this order: the flight's events, its samples,
// its CSV and the throw's initial state read these 16 numbers. A model with states of its own
// declares these two and then its own blocks (FlightIntegrator's Dynamics::kStateBlocks).
inline constexpr std::array<StateBlock, 2> kBuiltInStateBlocks = {
    StateBlock{"rigid_body", kRigidBodyStateSize, 1.0},
    StateBlock{"inflow", kInflowStateSize, 1.0}};

// The size of a state made of these blocks.
template <std::size_t K>
constexpr int StateSizeOf(const std::array<StateBlock, K>& blocks) {
  int size = 0;
  for (const StateBlock& b : blocks) size += b.size;
  return size;
}

// Whether the blocks begin with kBuiltInStateBlocks (same sizes and scales) and every block has
// a positive size and a positive, finite error scale: what a model's layout must satisfy.
template <std::size_t K>
constexpr bool IsValidStateLayout(const std::array<StateBlock, K>& blocks) {
  if (K < kBuiltInStateBlocks.size()) return false;
  for (std::size_t i = 0; i < kBuiltInStateBlocks.size(); ++i) {
    if (blocks[i].size != kBuiltInStateBlocks[i].size ||
        blocks[i].error_scale != kBuiltInStateBlocks[i].error_scale) {
      return false;
    }
  }
  for (const StateBlock& b : blocks) {
    if (b.size <= 0 || !(b.error_scale > 0.0) || b.error_scale > 1e300) return false;
  }
  return true;
}

// Each component's error scale, block by block. Precondition: N == StateSizeOf(blocks) (the
// integrator derives N from the blocks); std::invalid_argument otherwise.
template <int N, std::size_t K>
Eigen::Matrix<double, N, 1> ErrorScalesOf(const std::array<StateBlock, K>& blocks) {
  static_assert(N > 0);
  if (StateSizeOf(blocks) != N) {
    throw std::invalid_argument("ErrorScalesOf: the blocks' sizes do not add up to N");
  }
  Eigen::Matrix<double, N, 1> scales;
  int i = 0;
  for (const StateBlock& b : blocks) {
    for (int j = 0; j < b.size; ++j) scales(i++) = b.error_scale;
  }
  return scales;
}

}  // namespace boomerang

#endif  // BOOMERANG_MODEL_STATE_H_
