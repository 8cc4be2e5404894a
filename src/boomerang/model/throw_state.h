// From the thrower's parameters to the initial state (model.md §7). Templated on the scalar so
// that the optimizer's local stage differentiates the flight with respect to the throw itself.
#ifndef BOOMERANG_MODEL_THROW_STATE_H_
#define BOOMERANG_MODEL_THROW_STATE_H_

#include <array>
#include <cmath>
#include <optional>
#include <string_view>

#include "boomerang/model/attitude.h"
#include "boomerang/model/problem.h"
#include "boomerang/model/state.h"

namespace boomerang {

template <typename T>
using ThrowVector = std::array<T, kThrowParameterCount>;

ThrowVector<double> ToThrowVector(const ThrowParameters& throw_parameters);
void SetFromThrowVector(const ThrowVector<double>& values, ThrowParameters* throw_parameters);

// The [throw] key of each parameter in problem files ("speed", "elevation_deg", ...).
std::string_view ThrowParameterKey(ThrowParameter parameter);

// The body axes at release, as rows of R_bi: the plane contains the velocity direction d, its
// normal z is the horizontal h turned about d towards up by the layover, then the plane is
// pitched nose-up about d x z, and body x is turned from d by the spin phase. h is the left
// horizontal for a right-handed boomerang (upper face to the left at zero layover) and the right
// one for a left-handed boomerang, whose spin phase also counts the other way round: the
// left-handed release is the mirror image of the right-handed one (docs/physics.md §10).
template <typename T>
Matrix3<T> ReleaseRotationBodyFromInertial(const T& elevation, const T& azimuth, const T& layover,
                                           const T& spin_phase, const T& pitch,
                                           double spin_sign = 1.0) {
  using std::cos;
  using std::sin;
  const Vector3<T> d(cos(elevation) * cos(azimuth), cos(elevation) * sin(azimuth), sin(elevation));
  const Vector3<T> h = T(spin_sign) * Vector3<T>(-sin(azimuth), cos(azimuth), T(0));
  // d x h_left is "up" across d; with h = -h_left it is -(d x h).
  const Vector3<T> z0 = cos(layover) * h + (T(spin_sign) * sin(layover)) * d.cross(h);
  // Pitch about e = d x z: z turns away from d, d turns towards z (both unit, orthogonal).
  const Vector3<T> z = cos(pitch) * z0 - sin(pitch) * d;
  const Vector3<T> d_in_plane = cos(pitch) * d + sin(pitch) * z0;
  const Vector3<T> x =
      cos(spin_phase) * d_in_plane + (T(spin_sign) * sin(spin_phase)) * z.cross(d_in_plane);
  const Vector3<T> y = z.cross(x);
  Matrix3<T> r_bi;
  r_bi.row(0) = x.transpose();
  r_bi.row(1) = y.transpose();
  r_bi.row(2) = z.transpose();
  return r_bi;
}

// The state at release. With attitude_zxz set, the attitude comes from it and layover, spin phase
// and pitch are unused; the velocity always follows speed, elevation and azimuth. A left-handed
// boomerang spins with omega_3 = -spin_rate. The inflow states start at zero.
template <typename T>
StateVector<T> InitialState(const ThrowVector<T>& p,
                            const std::optional<Eigen::Vector3d>& attitude_zxz,
                            Handedness handedness = Handedness::kRight) {
  const double spin_sign = handedness == Handedness::kRight ? 1.0 : -1.0;
  using std::cos;
  using std::sin;
  const auto at = [&](ThrowParameter k) -> const T& { return p[static_cast<int>(k)]; };
  const T& elevation = at(ThrowParameter::kElevation);
  const T& azimuth = at(ThrowParameter::kAzimuth);
  const Matrix3<T> r_bi =
      attitude_zxz ? RotationFromZxz<T>(attitude_zxz->cast<T>())
                   : ReleaseRotationBodyFromInertial<T>(
                         elevation, azimuth, at(ThrowParameter::kLayover),
                         at(ThrowParameter::kSpinPhase), at(ThrowParameter::kPitch), spin_sign);
  StateVector<T> x;
  PositionInertial(x) = Vector3<T>(T(0), T(0), at(ThrowParameter::kReleaseHeight));
  VelocityInertial(x) =
      at(ThrowParameter::kSpeed) *
      Vector3<T>(cos(elevation) * cos(azimuth), cos(elevation) * sin(azimuth), sin(elevation));
  AttitudeQuaternion(x) = QuaternionFromRotation<T>(r_bi);
  OmegaBody(x) = Vector3<T>(T(0), T(0), T(spin_sign) * at(ThrowParameter::kSpinRate));
  // The air is at rest when the boomerang leaves the hand: no wake, no induced velocity yet.
  InflowStates(x).setZero();
  return x;
}

inline StateVector<double> InitialState(const ThrowParameters& throw_parameters,
                                        Handedness handedness = Handedness::kRight) {
  return InitialState<double>(ToThrowVector(throw_parameters), throw_parameters.attitude_zxz,
                              handedness);
}

}  // namespace boomerang

#endif  // BOOMERANG_MODEL_THROW_STATE_H_
