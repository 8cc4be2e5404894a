// Blade-element aerodynamics (model.md §6): every arm is cut into Gauss-Legendre stations; each
// sees the air with the whole body rate, V_b + omega x r, and its section polar over +-180 deg
// gives lift, drag and pitching moment per unit span; forces and their moments about G are summed.
// With phase copies (phases > 1) the same sum is the average over one revolution of the spin:
// the boomerang turned by 2 pi j / phases about z, each copy weighted 1 / phases (the averaged
// model, docs/physics.md).
//
// How it is computed (docs/performance.md, issue 13). The stations are kept as arrays, one per
// quantity, and the loop over them resolves the polar's kind once, outside the loop; it has no
// branches on the data, so the compiler vectorises it across stations, and it is compiled for
// three instruction sets (x86-64, -v3 with AVX2, -v4 with AVX-512) of which the processor's best
// is chosen at run time. For a ceres::Jet the loads are not flown through on Jets: the loop runs
// once on Dual2 numbers, which give each station's section loads and their derivatives with
// respect to its airspeed (u_c, u_n), and the Jacobian of the loads with respect to their ten
// inputs (v_air_body, omega_body, the inflow's uniform part and gradient) follows by the chain
// rule; the Jet's derivatives are that Jacobian times the inputs' derivatives. The physics of a
// station is written once (SectionLoads, blade_element_aerodynamics.cc) for both.
#ifndef BOOMERANG_AERO_BLADE_ELEMENT_AERODYNAMICS_H_
#define BOOMERANG_AERO_BLADE_ELEMENT_AERODYNAMICS_H_

#include <Eigen/Core>
#include <type_traits>
#include <vector>

#include "boomerang/aero/aerodynamic_loads.h"
#include "boomerang/aero/airfoil_polar.h"
#include "boomerang/body/planform.h"
#include "boomerang/core/scalar.h"

namespace boomerang {

// One quadrature point: where it is, how its section is oriented, and its share of the span.
struct BladeStation {
  Eigen::Vector3d position_body;  // [m] from G, on the load line
  Eigen::Vector3d chord_body;     // unit, towards the leading edge
  Eigen::Vector3d normal_body;    // unit, out of the upper face
  Eigen::Vector3d nose_up_axis;   // chord x normal: the axis of a nose-up pitching moment
  double force_factor = 0.0;      // 1/2 rho c w [kg/m^2 * m]: span weight w times the chord c
  double moment_factor = 0.0;     // 1/2 rho c^2 w, for C_M
  double lift_factor = 1.0;  // its arm's lifting-line share of the lift (tip_loss.h); 1 without
};

// The induced velocity of the boomerang's wake at its disc (InflowModel, docs/physics.md §11.2):
// at a station r the air moves by -(uniform + gradient_body . r) along the body's z, against the
// thrust. Zero: the undisturbed air.
template <typename T>
struct InducedInflow {
  T uniform = T(0);                               // [m/s]
  Vector3<T> gradient_body = Vector3<T>::Zero();  // [1/s], in the disc plane
};

// What the loads depend on, in this order: v_air_body (3), omega_body (3), inflow.uniform,
// inflow.gradient_body (3); and the section's scales, in which the loads are affine (each
// station's lift is linear in the lift scale, its drag in the drag scale), so that their
// derivatives need no column of the Jacobian (BladeElementAerodynamics::Loads).
inline constexpr int kBladeLoadInputs = 10;
struct BladeLoadInputs {
  double v_air_body[3];
  double omega_body[3];
  double inflow_uniform;
  double inflow_gradient_body[3];
  double lift_scale = 1.0;
  double drag_scale = 1.0;
};

// d(force_body, torque_body) / d(BladeLoadInputs): rows force then torque.
using BladeLoadJacobian = Eigen::Matrix<double, 6, kBladeLoadInputs, Eigen::RowMajor>;

// The stations as one array per quantity (the loop's form), and each station's in-plane
// airspeed gradients: u_c = u . chord and u_n = u . normal are linear in the inputs, with
// d(u_c)/d(inputs) = (chord, r x chord, chord_z, chord_z r), likewise for u_n.
struct BladeStationArrays {
  int count = 0;
  std::vector<double> x, y, z;
  std::vector<double> chord_x, chord_y, chord_z;
  std::vector<double> normal_x, normal_y, normal_z;
  std::vector<double> nose_up_x, nose_up_y, nose_up_z;
  std::vector<double> force_factor, moment_factor, lift_factor;
  // Input c's entry of station k at [c * padded_count + k], padded_count being count rounded up
  // to a whole number of vector lanes (the padding zero), so that the Jacobian's sums over the
  // stations run in whole vectors.
  int padded_count = 0;
  std::vector<double> chord_gradient, normal_gradient;
};

namespace internal {
// The loads of the stations s in double: the station loop, compiled per instruction set
// (blade_element_aerodynamics.cc). Called straight from the inline Loads below, so that the
// right-hand side pays one call into the clone, not two.
AerodynamicLoads<double> StationLoadSum(const BladeStationArrays& s, const AirfoilPolar& polar,
                                        const BladeLoadInputs& in);
}  // namespace internal

class BladeElementAerodynamics {
 public:
  // Precondition: stations_per_strip in [1, 256], phases in [1, 256], load_line_chord_fraction
  // in [0, 1], scales finite and >= 0; throws std::invalid_argument otherwise. With tip_loss
  // each strip's lift is its lifting-line share (tip_loss.h); scales multiply every station's
  // C_L and C_D (Loads without scales uses these).
  BladeElementAerodynamics(const std::vector<AeroStrip>& strips, const AirfoilPolar& polar,
                           double air_density, int stations_per_strip,
                           double load_line_chord_fraction, int phases = 1, bool tip_loss = false,
                           const SectionScales<double>& scales = {});

  const std::vector<BladeStation>& stations() const { return stations_; }
  const AirfoilPolar& polar() const { return polar_; }
  const SectionScales<double>& scales() const { return scales_; }

  // v_air_body: G's velocity relative to the undisturbed air, body frame [m/s]; omega_body
  // [rad/s]; inflow: the wake's induced velocity at the disc. With the constructor's scales.
  template <typename T>
  AerodynamicLoads<T> Loads(const Vector3<T>& v_air_body, const Vector3<T>& omega_body,
                            const InducedInflow<T>& inflow = {}) const {
    return LoadsWithScales<T, double>(v_air_body, omega_body, inflow, scales_);
  }

  // Loads with the section's scales given, in P: double, or T itself when a fit frees them. The
  // loads are affine in the scales, F = F(0, 0) + s_L (F(1, 0) - F(0, 0)) + s_D (F(0, 1) - F(0,
  // 0)), so free scales' derivatives are three more evaluations in double (F(0, 0), F(1, 0), F(0,
  // 1)), made only when a scale carries a derivative: not a Jacobian column that every Jet flight
  // would pay for.
  template <typename T, typename P>
  AerodynamicLoads<T> LoadsWithScales(const Vector3<T>& v_air_body, const Vector3<T>& omega_body,
                                      const InducedInflow<T>& inflow,
                                      const SectionScales<P>& scales) const {
    static_assert(std::is_same_v<P, double> || std::is_same_v<P, T>);
    const T* inputs[kBladeLoadInputs] = {&v_air_body(0),           &v_air_body(1),
                                         &v_air_body(2),           &omega_body(0),
                                         &omega_body(1),           &omega_body(2),
                                         &inflow.uniform,          &inflow.gradient_body(0),
                                         &inflow.gradient_body(1), &inflow.gradient_body(2)};
    BladeLoadInputs in;
    double* values[kBladeLoadInputs] = {&in.v_air_body[0],           &in.v_air_body[1],
                                        &in.v_air_body[2],           &in.omega_body[0],
                                        &in.omega_body[1],           &in.omega_body[2],
                                        &in.inflow_uniform,          &in.inflow_gradient_body[0],
                                        &in.inflow_gradient_body[1], &in.inflow_gradient_body[2]};
    for (int j = 0; j < kBladeLoadInputs; ++j) *values[j] = ScalarPart(*inputs[j]);
    in.lift_scale = ScalarPart(scales.lift);
    in.drag_scale = ScalarPart(scales.drag);
    if constexpr (std::is_same_v<T, double>) {
      return Loads(in);
    } else {
      BladeLoadJacobian jacobian;
      const AerodynamicLoads<double> value = LoadsAndJacobian(in, &jacobian);
      // Each input minus its value: its derivative parts alone.
      T derivative[kBladeLoadInputs];
      for (int j = 0; j < kBladeLoadInputs; ++j) derivative[j] = *inputs[j] - T(*values[j]);
      AerodynamicLoads<T> loads;
      for (int i = 0; i < 6; ++i) {
        T sum = T(i < 3 ? value.force_body(i) : value.torque_body(i - 3));
        for (int j = 0; j < kBladeLoadInputs; ++j) sum += jacobian(i, j) * derivative[j];
        (i < 3 ? loads.force_body(i) : loads.torque_body(i - 3)) = sum;
      }
      if constexpr (!std::is_same_v<P, double>) {
        // A fit that frees the mass or the wind but not the scales pays nothing here.
        if (!IsConstant(scales.lift) || !IsConstant(scales.drag)) {
          AddScaleDerivatives(in, scales, &loads);
        }
      }
      return loads;
    }
  }

  // The loads in double, and with their Jacobian (what Loads uses for a Jet), with the scales
  // that inputs carry (1 unless set), not the constructor's.
  AerodynamicLoads<double> Loads(const BladeLoadInputs& inputs) const {
    return internal::StationLoadSum(arrays_, polar_, inputs);
  }
  AerodynamicLoads<double> LoadsAndJacobian(const BladeLoadInputs& inputs,
                                            BladeLoadJacobian* jacobian) const;

 private:
  // The free scales' derivative parts, from the loads' affinity in them (LoadsWithScales).
  template <typename T>
  void AddScaleDerivatives(const BladeLoadInputs& in, const SectionScales<T>& scales,
                           AerodynamicLoads<T>* loads) const {
    BladeLoadInputs neither = in, lift_only = in, drag_only = in;
    neither.lift_scale = neither.drag_scale = 0.0;
    lift_only.lift_scale = 1.0;
    lift_only.drag_scale = 0.0;
    drag_only.lift_scale = 0.0;
    drag_only.drag_scale = 1.0;
    const AerodynamicLoads<double> base = Loads(neither);
    const AerodynamicLoads<double> lift = Loads(lift_only);
    const AerodynamicLoads<double> drag = Loads(drag_only);
    const T d_lift = scales.lift - T(ScalarPart(scales.lift));
    const T d_drag = scales.drag - T(ScalarPart(scales.drag));
    for (int i = 0; i < 3; ++i) {
      loads->force_body(i) += (lift.force_body(i) - base.force_body(i)) * d_lift +
                              (drag.force_body(i) - base.force_body(i)) * d_drag;
      loads->torque_body(i) += (lift.torque_body(i) - base.torque_body(i)) * d_lift +
                               (drag.torque_body(i) - base.torque_body(i)) * d_drag;
    }
  }

  AirfoilPolar polar_;
  SectionScales<double> scales_;
  std::vector<BladeStation> stations_;
  BladeStationArrays arrays_;
};

}  // namespace boomerang

#endif  // BOOMERANG_AERO_BLADE_ELEMENT_AERODYNAMICS_H_
