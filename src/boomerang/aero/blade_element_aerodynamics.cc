#include "boomerang/aero/blade_element_aerodynamics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "boomerang/aero/dual2.h"
#include "boomerang/aero/tip_loss.h"
#include "boomerang/core/gauss_legendre.h"
#include "boomerang/core/units.h"

// The loops below are compiled once per instruction set and the processor's best is chosen when
// the program starts (GCC's target_clones, an ELF ifunc), so that one portable binary uses AVX2
// or AVX-512 where it can: they vectorise across stations, and 4 or 8 lanes instead of SSE2's 2
// made the loads 3-4 times faster (docs/performance.md). The file is compiled with
// -ffp-contract=off, so every clone rounds alike and the results are the same bits on every
// processor. Elsewhere (another compiler, another platform) the loops are compiled once.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define BOOMERANG_STATION_LOOP \
  __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4"), flatten))
#else
#define BOOMERANG_STATION_LOOP
#endif

namespace boomerang {
namespace {

// Stations are taken this many at a time: the per-station results of a block sit in arrays on
// the stack (the vectorised part), and are then summed in station order (so the block's size
// does not change the loads' sums; the Jacobian's partial sums are added block by block, so
// its last bits do). Measured on the sport V's 16 stations (bench/simulation_benchmark): the
// loads in double take 16 at a time (the right-hand side 183-184 ns against 185-186 with 24, a
// block whose stations fit it, of a size known to the compiler; earlier, before other changes,
// 24 had measured 192 ns against 207 with 32 and 256 with 8; the tri-blade's 24 stations, 16 + 8,
// fly as fast as in one block of 24); the loads with their derivatives 24 (on Jets 545 ns, 585
// with 32, 610 with 16).
constexpr int kValueBlock = 16;
constexpr int kDerivativeBlock = 24;
// The Jacobian's sums over stations run in this many partial sums (8: one AVX-512 register);
// kDerivativeBlock is a multiple of it.
constexpr int kLanes = 8;
static_assert(kDerivativeBlock % kLanes == 0);

// n rounded up to a whole number of lanes.
constexpr int RoundUpToLanes(int n) { return (n + kLanes - 1) / kLanes * kLanes; }

// Below this |u|^2 [m^2/s^2] a station is at rest in the air: it carries no load, and alpha is
// undefined there.
constexpr double kStationAtRest = 1e-20;

// One station's section loads from its airspeed in the section's plane, u_c along the chord and
// u_n along the normal (docs/physics.md §10.2): alpha = atan2(-u_n, u_c), and with the lift
// along L = (-u_n chord + u_c normal) / |u| and the drag along D = -(u_c chord + u_n normal) / |u|,
// dF = force_factor (along_chord chord + along_normal normal), and the pitching moment [N m]
// about the nose-up axis. S is double for the values and Dual2 for their derivatives in
// (u_c, u_n). `at_rest` says the station carries no load (its outputs are then to be ignored).
template <typename S, typename Section>
inline void SectionLoads(const Section& section, const S& u_chord, const S& u_normal,
                         double lift_factor, double drag_scale, double moment_factor,
                         S* along_chord, S* along_normal, S* moment, bool* at_rest) {
  using std::sqrt;
  const S speed_squared = u_chord * u_chord + u_normal * u_normal;
  // A NaN speed is not at rest: it must reach the state, where the integrator sees it.
  *at_rest = ScalarPart(speed_squared) < kStationAtRest;
  const S speed = sqrt(*at_rest ? S(1.0) : speed_squared);
  const S inverse_speed = 1.0 / speed;
  // alpha = atan2(-u_n, u_c): positive when the air meets the lower face.
  const SectionCoefficients<S> c = section.At(u_chord * inverse_speed, -u_normal * inverse_speed);
  const S lift = c.lift * lift_factor;
  const S drag = c.drag * drag_scale;  // times 1 it rounds as c.drag
  *along_chord = speed * (-lift * u_normal - drag * u_chord);
  *along_normal = speed * (lift * u_chord - drag * u_normal);
  *moment = (moment_factor * speed_squared) * c.moment;
}

// The element's airspeed in its section's plane: u = v + omega x r, and the wake's downwash moves
// the air along -z, so the element moves through it along +z by as much.
inline void StationAirspeed(const BladeStationArrays& s, const BladeLoadInputs& in, int k,
                            double* u_chord, double* u_normal) {
  const double rx = s.x[k], ry = s.y[k], rz = s.z[k];
  const double* v = in.v_air_body;
  const double* w = in.omega_body;
  const double* g = in.inflow_gradient_body;
  const double ux = v[0] + (w[1] * rz - w[2] * ry);
  const double uy = v[1] + (w[2] * rx - w[0] * rz);
  const double uz =
      (v[2] + (w[0] * ry - w[1] * rx)) + (in.inflow_uniform + (g[0] * rx + g[1] * ry + g[2] * rz));
  // The spanwise part is dropped.
  *u_chord = ux * s.chord_x[k] + uy * s.chord_y[k] + uz * s.chord_z[k];
  *u_normal = ux * s.normal_x[k] + uy * s.normal_y[k] + uz * s.normal_z[k];
}

// The force and the torque about G of stations [first, first + n), n <= kSize, into the six
// per-station arrays.
template <int kSize>
struct BlockLoads {
  double force[3][kSize];
  double torque[3][kSize];
};

template <typename Section>
inline void StationLoadsBlock(const BladeStationArrays& s, const Section& section,
                              const BladeLoadInputs& in, int first, int n,
                              BlockLoads<kValueBlock>* out) {
  for (int j = 0; j < n; ++j) {
    const int k = first + j;
    double u_chord, u_normal, along_chord, along_normal, moment;
    bool at_rest;
    StationAirspeed(s, in, k, &u_chord, &u_normal);
    // The lift scale joins the station's lift factor (times 1 it rounds as before).
    SectionLoads<double>(section, u_chord, u_normal, s.lift_factor[k] * in.lift_scale,
                         in.drag_scale, s.moment_factor[k], &along_chord, &along_normal, &moment,
                         &at_rest);
    // A product, not a select: a select lets the compiler skip the station's work under a mask,
    // and masked table lookups do not vectorise. The outputs of a station at rest are finite.
    // Applied to the force factor and the moment, two products instead of six (times 1 they
    // round as before).
    const double carries = at_rest ? 0.0 : 1.0;
    const double ff = s.force_factor[k] * carries;
    const double carried_moment = moment * carries;
    const double fx = ff * (along_chord * s.chord_x[k] + along_normal * s.normal_x[k]);
    const double fy = ff * (along_chord * s.chord_y[k] + along_normal * s.normal_y[k]);
    const double fz = ff * (along_chord * s.chord_z[k] + along_normal * s.normal_z[k]);
    const double rx = s.x[k], ry = s.y[k], rz = s.z[k];
    out->force[0][j] = fx;
    out->force[1][j] = fy;
    out->force[2][j] = fz;
    out->torque[0][j] = (ry * fz - rz * fy) + carried_moment * s.nose_up_x[k];
    out->torque[1][j] = (rz * fx - rx * fz) + carried_moment * s.nose_up_y[k];
    out->torque[2][j] = (rx * fy - ry * fx) + carried_moment * s.nose_up_z[k];
  }
}

template <typename Section>
inline AerodynamicLoads<double> SumStationLoads(const BladeStationArrays& s, const Section& section,
                                                const BladeLoadInputs& in) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  BlockLoads<kValueBlock> block;
  for (int first = 0; first < s.count; first += kValueBlock) {
    const int n = std::min(kValueBlock, s.count - first);
    StationLoadsBlock(s, section, in, first, n, &block);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < 3; ++i) {
        force(i) += block.force[i][j];
        torque(i) += block.torque[i][j];
      }
    }
  }
  return {force, torque};
}

// The same stations' loads, and the derivatives of each station's force and torque with respect
// to its u_c (lane 0) and u_n (lane 1).
struct BlockLoadDerivatives {
  BlockLoads<kDerivativeBlock> loads;
  double by_chord[6][kDerivativeBlock];
  double by_normal[6][kDerivativeBlock];
};

template <typename Section>
inline void StationLoadDerivativesBlock(const BladeStationArrays& s, const Section& section,
                                        const BladeLoadInputs& in, int first, int n,
                                        BlockLoadDerivatives* out) {
  for (int j = 0; j < n; ++j) {
    const int k = first + j;
    double u_chord, u_normal;
    StationAirspeed(s, in, k, &u_chord, &u_normal);
    Dual2 along_chord, along_normal, moment;
    bool at_rest;
    SectionLoads<Dual2>(section, Dual2(u_chord, 1.0, 0.0), Dual2(u_normal, 0.0, 1.0),
                        s.lift_factor[k] * in.lift_scale, in.drag_scale, s.moment_factor[k],
                        &along_chord, &along_normal, &moment, &at_rest);
    const double ff = s.force_factor[k];
    const double cx = s.chord_x[k], cy = s.chord_y[k], cz = s.chord_z[k];
    const double nx = s.normal_x[k], ny = s.normal_y[k], nz = s.normal_z[k];
    const double ax = s.nose_up_x[k], ay = s.nose_up_y[k], az = s.nose_up_z[k];
    const double rx = s.x[k], ry = s.y[k], rz = s.z[k];
    // dF = ff (along_chord chord + along_normal normal), dtau = r x dF + moment nose_up, and the
    // same for each derivative lane.
    const auto station = [&](double chord_part, double normal_part, double moment_part, double* f,
                             double* t) {
      f[0] = ff * (chord_part * cx + normal_part * nx);
      f[1] = ff * (chord_part * cy + normal_part * ny);
      f[2] = ff * (chord_part * cz + normal_part * nz);
      t[0] = (ry * f[2] - rz * f[1]) + moment_part * ax;
      t[1] = (rz * f[0] - rx * f[2]) + moment_part * ay;
      t[2] = (rx * f[1] - ry * f[0]) + moment_part * az;
    };
    double f[3], t[3], fc[3], tc[3], fn[3], tn[3];
    station(along_chord.a, along_normal.a, moment.a, f, t);
    station(along_chord.d0, along_normal.d0, moment.d0, fc, tc);
    station(along_chord.d1, along_normal.d1, moment.d1, fn, tn);
    const double carries = at_rest ? 0.0 : 1.0;  // a product, as in StationLoadsBlock
    for (int i = 0; i < 3; ++i) {
      out->loads.force[i][j] = carries * f[i];
      out->loads.torque[i][j] = carries * t[i];
      out->by_chord[i][j] = carries * fc[i];
      out->by_chord[3 + i][j] = carries * tc[i];
      out->by_normal[i][j] = carries * fn[i];
      out->by_normal[3 + i][j] = carries * tn[i];
    }
  }
}

template <typename Section>
inline AerodynamicLoads<double> SumStationLoadsAndJacobian(const BladeStationArrays& s,
                                                           const Section& section,
                                                           const BladeLoadInputs& in,
                                                           double jacobian[6][kBladeLoadInputs]) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  for (int i = 0; i < 6; ++i) {
    for (int c = 0; c < kBladeLoadInputs; ++c) jacobian[i][c] = 0.0;
  }
  BlockLoadDerivatives block;
  for (int first = 0; first < s.count; first += kDerivativeBlock) {
    const int n = std::min(kDerivativeBlock, s.count - first);
    StationLoadDerivativesBlock(s, section, in, first, n, &block);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < 3; ++i) {
        force(i) += block.loads.force[i][j];
        torque(i) += block.loads.torque[i][j];
      }
    }
    // The chain rule through u_c and u_n, which are linear in the inputs: entry (i, c) of the
    // Jacobian gains sum_j by_chord_ij chord_gradient_cj + by_normal_ij normal_gradient_cj, summed
    // over the stations in kLanes partial sums (whole vectors), then those in a fixed order.
    // Accumulated into `jacobian` station by station instead, the compiler kept every entry in
    // memory, scalar: two thirds of the loads' Jacobian (docs/performance.md, issue 13).
    const int padded_n = RoundUpToLanes(n);
    for (int i = 0; i < 6; ++i) {
      for (int j = n; j < padded_n; ++j) block.by_chord[i][j] = block.by_normal[i][j] = 0.0;
    }
    for (int i = 0; i < 6; ++i) {
      for (int c = 0; c < kBladeLoadInputs; ++c) {
        const double* chord_gradient = &s.chord_gradient[c * s.padded_count + first];
        const double* normal_gradient = &s.normal_gradient[c * s.padded_count + first];
        double lanes[kLanes] = {};
        for (int j = 0; j < padded_n; j += kLanes) {
          for (int l = 0; l < kLanes; ++l) {
            lanes[l] += block.by_chord[i][j + l] * chord_gradient[j + l] +
                        block.by_normal[i][j + l] * normal_gradient[j + l];
          }
        }
        double sum = 0.0;
        for (int l = 0; l < kLanes; ++l) sum += lanes[l];
        jacobian[i][c] += sum;
      }
    }
  }
  return {force, torque};
}

BOOMERANG_STATION_LOOP
AerodynamicLoads<double> DispatchedLoadsAndJacobian(const BladeStationArrays& s,
                                                    const AirfoilPolar& polar,
                                                    const BladeLoadInputs& in,
                                                    double jacobian[6][kBladeLoadInputs]) {
  return polar.Visit(
      [&](const auto& section) { return SumStationLoadsAndJacobian(s, section, in, jacobian); });
}

BladeStationArrays ToArrays(const std::vector<BladeStation>& stations) {
  BladeStationArrays a;
  a.count = static_cast<int>(stations.size());
  for (const BladeStation& s : stations) {
    const Eigen::Vector3d& r = s.position_body;
    a.x.push_back(r(0));
    a.y.push_back(r(1));
    a.z.push_back(r(2));
    a.chord_x.push_back(s.chord_body(0));
    a.chord_y.push_back(s.chord_body(1));
    a.chord_z.push_back(s.chord_body(2));
    a.normal_x.push_back(s.normal_body(0));
    a.normal_y.push_back(s.normal_body(1));
    a.normal_z.push_back(s.normal_body(2));
    a.nose_up_x.push_back(s.nose_up_axis(0));
    a.nose_up_y.push_back(s.nose_up_axis(1));
    a.nose_up_z.push_back(s.nose_up_axis(2));
    a.force_factor.push_back(s.force_factor);
    a.moment_factor.push_back(s.moment_factor);
    a.lift_factor.push_back(s.lift_factor);
  }
  // u_c = u . chord with u = v + omega x r + (v_0 + g . r) z, and (omega x r) . chord =
  // omega . (r x chord).
  a.padded_count = RoundUpToLanes(a.count);
  a.chord_gradient.assign(static_cast<std::size_t>(kBladeLoadInputs) * a.padded_count, 0.0);
  a.normal_gradient.assign(a.chord_gradient.size(), 0.0);
  for (int k = 0; k < a.count; ++k) {
    const Eigen::Vector3d& r = stations[k].position_body;
    const auto fill_gradient = [&](const Eigen::Vector3d& axis, std::vector<double>* gradient) {
      const Eigen::Vector3d r_cross = r.cross(axis);
      const double entries[kBladeLoadInputs] = {
          axis(0),    axis(1), axis(2),        r_cross(0),     r_cross(1),
          r_cross(2), axis(2), axis(2) * r(0), axis(2) * r(1), axis(2) * r(2)};
      for (int c = 0; c < kBladeLoadInputs; ++c) (*gradient)[c * a.padded_count + k] = entries[c];
    };
    fill_gradient(stations[k].chord_body, &a.chord_gradient);
    fill_gradient(stations[k].normal_body, &a.normal_gradient);
  }
  return a;
}

}  // namespace

namespace internal {
BOOMERANG_STATION_LOOP
AerodynamicLoads<double> StationLoadSum(const BladeStationArrays& s, const AirfoilPolar& polar,
                                        const BladeLoadInputs& in) {
  return polar.Visit([&](const auto& section) { return SumStationLoads(s, section, in); });
}
}  // namespace internal

BladeElementAerodynamics::BladeElementAerodynamics(const std::vector<AeroStrip>& strips,
                                                   const AirfoilPolar& polar, double air_density,
                                                   int stations_per_strip,
                                                   double load_line_chord_fraction, int phases,
                                                   bool tip_loss,
                                                   const SectionScales<double>& scales)
    : polar_(polar), scales_(scales) {
  if (!AreValidSectionScales(scales.lift, scales.drag)) {
    throw std::invalid_argument("BladeElementAerodynamics: scales must be finite and >= 0");
  }
  if (phases < 1 || phases > 256) {
    throw std::invalid_argument("BladeElementAerodynamics: phases must be in [1, 256]");
  }
  if (!(load_line_chord_fraction >= 0.0 && load_line_chord_fraction <= 1.0)) {
    throw std::invalid_argument(
        "BladeElementAerodynamics: load_line_chord_fraction must be in [0, 1]");
  }
  const QuadratureRule rule = GaussLegendreRule(stations_per_strip);
  for (int j = 0; j < phases; ++j) {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(2.0 * kPi * j / phases, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (const AeroStrip& strip : strips) {
      const double lift_fraction =
          tip_loss ? ArmLiftFraction(strip.length, 0.5 * (strip.root_chord + strip.tip_chord))
                   : 1.0;
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        const double s = 0.5 * strip.length * (rule.nodes[k] + 1.0);  // from the root
        const double chord =
            strip.root_chord + (strip.tip_chord - strip.root_chord) * s / strip.length;
        const double span_weight = 0.5 * strip.length * rule.weights[k] / phases;
        // The strip runs on the mid-chord line; the load line is (1/2 - f) c ahead of it.
        const Eigen::Vector3d position =
            strip.root_body + s * strip.span_body +
            (0.5 - load_line_chord_fraction) * chord * strip.chord_body;
        BladeStation station;
        station.position_body = turn * position;
        station.chord_body = turn * strip.chord_body;
        station.normal_body = turn * strip.normal_body;
        station.nose_up_axis = station.chord_body.cross(station.normal_body);
        station.force_factor = 0.5 * air_density * chord * span_weight;
        station.moment_factor = station.force_factor * chord;
        station.lift_factor = lift_fraction;
        stations_.push_back(station);
      }
    }
  }
  arrays_ = ToArrays(stations_);
}

AerodynamicLoads<double> BladeElementAerodynamics::LoadsAndJacobian(
    const BladeLoadInputs& inputs, BladeLoadJacobian* jacobian) const {
  double rows[6][kBladeLoadInputs];
  const AerodynamicLoads<double> loads = DispatchedLoadsAndJacobian(arrays_, polar_, inputs, rows);
  for (int i = 0; i < 6; ++i) {
    for (int c = 0; c < kBladeLoadInputs; ++c) (*jacobian)(i, c) = rows[i][c];
  }
  return loads;
}

}  // namespace boomerang
