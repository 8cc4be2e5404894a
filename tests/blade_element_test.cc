// The blade-element and averaged models: agreement with the paper's closed forms where their
// assumptions coincide, convergence in the number of stations, mirror symmetry, Galilean
// invariance under a steady wind, the wind's power law, and the averaged loads.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "boomerang/aero/airfoil_polar.h"
#include "boomerang/aero/blade_element_aerodynamics.h"
#include "boomerang/body/two_wing_geometry.h"
#include "boomerang/flight/boomerang_dynamics.h"
#include "boomerang/flight/flight_integrator.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/model/state.h"
#include "boomerang/model/throw_state.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// model.md §6: the paper's model is the blade-element one restricted to the lifting spans
// (x > 0 on arm 1, y > 0 on arm 2), with constant coefficients, loads on the mid-chord lines and
// the paper's drag reference (C_D e instead of C_D c). Where every element meets the air on its
// leading edge in the plane (V_z = 0, omega_1 = omega_2 = 0, u_c > 0 along both spans) the two
// integrate the same polynomials, which 2-point Gauss-Legendre integrates exactly: the force and
// the lift torques agree to rounding. (The paper has no drag torque about z; the comparison
// leaves torque_z out.)
TEST(BladeElement, EqualsThePaperClosedFormsWhereTheirAssumptionsCoincide) {
  const Problem p = testing::PaperStandardProblem();
  const TwoWingGeometry g(p.boomerang);
  const double lb = g.lifting_span(), d = g.lift_line_offset();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const double l = p.boomerang.arm_width;
  const std::vector<AeroStrip> lifting_spans = {{Eigen::Vector3d(0, -d, 0), x, y, z, lb, l, l},
                                                {Eigen::Vector3d(-d, 0, 0), y, -x, z, lb, l, l}};
  AirfoilPolarSpec constant;
  constant.kind = PolarKind::kConstant;
  constant.lift_at_zero = p.aerodynamics.lift_coefficient;
  constant.drag_minimum = p.aerodynamics.drag_coefficient * p.boomerang.thickness / l;
  const double rho = p.environment.air_density;
  const PaperAerodynamics paper(g, p.aerodynamics, rho);
  for (int stations : {2, 3, 8}) {
    const BladeElementAerodynamics blade(lifting_spans, AirfoilPolar(constant), rho, stations, 0.5);
    // u_c = V_y + w3 x on arm 1 and w3 y - V_x on arm 2: positive with V_x < 0 < V_y.
    for (const Eigen::Vector3d& v : {Eigen::Vector3d(-3, 4, 0), Eigen::Vector3d(-20, 1, 0)}) {
      const Eigen::Vector3d omega(0, 0, 60);
      const AerodynamicLoads<double> a = paper.Loads<double>(v, omega);
      const AerodynamicLoads<double> b = blade.Loads<double>(v, omega);
      const double scale = a.force_body.norm() + a.torque_body.norm();
      EXPECT_LT((a.force_body - b.force_body).norm(), 1e-14 * scale) << stations;
      EXPECT_LT((a.torque_body - b.torque_body).head<2>().norm(), 1e-14 * scale) << stations;
    }
  }
}

// The loads of a state with reversed flow and the stall blend in the span, as the stations are
// doubled. The integrand is C^1 (the smoothstep blend) and otherwise smooth, so Gauss-Legendre
// converges at least as N^-2; over two doublings the error must fall by 16.
TEST(BladeElement, LoadsConvergeAsTheStationsAreDoubled) {
  const Problem p = testing::AzumaVShapeProblem();
  const Planform planform(p.boomerang);
  const AirfoilPolar polar(p.aerodynamics.polar);
  const auto loads = [&](int n) {
    const BladeElementAerodynamics blade(planform.strips(), polar, 1.225, n, 0.25);
    // 12 m/s in the plane at 63 rad/s: the retreating arm's inner part sees reversed flow; the
    // inflow of 2 m/s and the tumbling rates put stalled and attached stations on one arm.
    return blade.Loads<double>(Eigen::Vector3d(12, 3, -2), Eigen::Vector3d(4, -6, 63));
  };
  const AerodynamicLoads<double> reference = loads(256), l8 = loads(8), l32 = loads(32);
  const auto relative = [](const Eigen::Vector3d& v, const Eigen::Vector3d& exact) {
    return (v - exact).norm() / exact.norm();
  };
  const double force8 = relative(l8.force_body, reference.force_body);
  const double force32 = relative(l32.force_body, reference.force_body);
  const double torque8 = relative(l8.torque_body, reference.torque_body);
  const double torque32 = relative(l32.torque_body, reference.torque_body);
  EXPECT_LT(force32, force8 / 16.0) << force8 << " " << force32;
  EXPECT_LT(torque32, torque8 / 16.0) << torque8 << " " << torque32;
  // The default 8 stations must not add an error larger than the section's own: Azuma's polar
  // is digitised within 0.003 in the coefficients (docs/validation.md §1), 5e-3 of its typical
  // C_L of 0.6, so the quadrature's relative error must be below that (docs/physics.md §10.2).
  const double polar_uncertainty = 0.003 / 0.6;
  EXPECT_LT(force8, polar_uncertainty) << force8;
  EXPECT_LT(torque8, polar_uncertainty) << torque8;
}

// The averaged model's loads are the resolved loads averaged over `phases` spin phases: turning
// the body by 2 pi j / phases about z and averaging gives the same sum.
TEST(BladeElement, AveragedLoadsAreThePhaseAverageOfTheResolvedLoads) {
  Problem p = testing::AzumaVShapeProblem();
  const Planform planform(p.boomerang);
  const AirfoilPolar polar(p.aerodynamics.polar);
  const int phases = 12;
  const BladeElementAerodynamics averaged(planform.strips(), polar, 1.225, 8, 0.25, phases);
  const BladeElementAerodynamics resolved(planform.strips(), polar, 1.225, 8, 0.25, 1);
  const Eigen::Vector3d v_disc(15, -4, 1.5);
  const Eigen::Vector3d omega(0, 0, 60);
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  for (int j = 0; j < phases; ++j) {
    // The body turned by theta: its frame sees the disc's vectors turned by -theta.
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(2 * kPi * j / phases, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const AerodynamicLoads<double> l = resolved.Loads<double>(turn.transpose() * v_disc, omega);
    force += turn * l.force_body / phases;
    torque += turn * l.torque_body / phases;
  }
  const AerodynamicLoads<double> a = averaged.Loads<double>(v_disc, omega);
  EXPECT_LT((a.force_body - force).norm(), 1e-13 * force.norm());
  EXPECT_LT((a.torque_body - torque).norm(), 1e-13 * torque.norm());
}

// The loads written out station by station, as docs/physics.md §10.2 states them: what the
// vectorised station loop (blade_element_aerodynamics.cc) must reproduce to rounding.
AerodynamicLoads<double> PlainSum(const BladeElementAerodynamics& blade, const Eigen::Vector3d& v,
                                  const Eigen::Vector3d& omega, const InducedInflow<double>& in) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  for (const BladeStation& s : blade.stations()) {
    const Eigen::Vector3d& r = s.position_body;
    Eigen::Vector3d u = v + omega.cross(r);
    u(2) += in.uniform + in.gradient_body.dot(r);
    const double u_c = u.dot(s.chord_body), u_n = u.dot(s.normal_body);
    const double q = std::sqrt(u_c * u_c + u_n * u_n);
    if (q * q < 1e-20) continue;
    SectionCoefficients<double> c = blade.polar().At<double>(u_c / q, -u_n / q);
    c.lift *= s.lift_factor;
    const Eigen::Vector3d d_force = s.force_factor * q *
                                    ((-c.lift * u_n - c.drag * u_c) * s.chord_body +
                                     (c.lift * u_c - c.drag * u_n) * s.normal_body);
    force += d_force;
    torque += r.cross(d_force) + s.moment_factor * q * q * c.moment * s.nose_up_axis;
  }
  return {force, torque};
}

// ---- One station by hand (issue 31) ----
// The loads of a single station computed here from their definitions, by vector geometry, with
// nothing of the code's own: the section's axes, its factors and the station's place are built
// from the arm's description, so that a sign, a factor or an axis wrong in the code shows.
//
// The arm: from (0.05, 0.02, 0) m along +x, 0.3 m long, chord 0.05 m, the leading edge towards
// +y, the upper face +z (chord x normal = span: a right-handed arm). One Gauss-Legendre station
// sits at mid-span with weight 2, i.e. it carries the whole span L; the load line is a quarter
// chord behind the leading edge, 1/4 c ahead of the mid-chord line the arm runs on.
constexpr double kArmLength = 0.3, kArmChord = 0.05, kAirDensity = 1.2;
const Eigen::Vector3d kArmRoot(0.05, 0.02, 0.0);
const Eigen::Vector3d kSpan = Eigen::Vector3d::UnitX(), kChord = Eigen::Vector3d::UnitY(),
                      kNormal = Eigen::Vector3d::UnitZ();
// A section whose coefficients are the same at every angle of attack (a table of two equal
// rows), so that only the geometry of the loads is tested: C_L, C_D and a nose-down C_M.
constexpr double kCl = 0.6, kCd = 0.05, kCm = -0.08;

AeroStrip OneArm() {
  AeroStrip strip;
  strip.root_body = kArmRoot;
  strip.span_body = kSpan;
  strip.chord_body = kChord;
  strip.normal_body = kNormal;
  strip.length = kArmLength;
  strip.root_chord = strip.tip_chord = kArmChord;
  return strip;
}

AirfoilPolar ConstantSectionWithMoment() {
  AirfoilPolarSpec spec;
  spec.kind = PolarKind::kTable;
  std::string error;
  const std::string table = fmt::format("-180, {0}, {1}, {2}\n180, {0}, {1}, {2}\n", kCl, kCd, kCm);
  EXPECT_TRUE(ParsePolarTable(table, "constant.csv", &spec.table, &error)) << error;
  return AirfoilPolar(spec);
}

struct HandLoads {
  Eigen::Vector3d force, torque;
};

// The station's loads from their definitions: the station moves through the local air at
// u = v + omega x r + (v_i) z (the wake moves the air by v_i along -z); its spanwise part does not
// count; the air meets it at w = -u. Drag is along w, lift across it in the section's plane,
// towards the upper face when the air comes from ahead and below (lift = w_hat x span, which is
// +normal for w = -chord); q = rho |u|^2 / 2; per unit span the force is q c (C_L lift_hat +
// C_D drag_hat) and the pitching moment q c^2 C_M about the span axis (a positive moment raises
// the leading edge: a small turn about +span takes the chord towards the normal, span x chord =
// normal). lift_share multiplies the lift alone (the tip loss).
HandLoads ByHand(const Eigen::Vector3d& v, const Eigen::Vector3d& omega, double inflow_uniform,
                 const Eigen::Vector3d& inflow_gradient, double lift_share) {
  const Eigen::Vector3d r = kArmRoot + 0.5 * kArmLength * kSpan + 0.25 * kArmChord * kChord;
  const double induced = inflow_uniform + inflow_gradient.dot(r);
  Eigen::Vector3d u = v + omega.cross(r) + induced * kNormal;
  u -= u.dot(kSpan) * kSpan;
  const double q = 0.5 * kAirDensity * u.squaredNorm();
  const Eigen::Vector3d drag_hat = -u.normalized();
  const Eigen::Vector3d lift_hat = drag_hat.cross(kSpan);
  const double span = kArmLength;
  HandLoads loads;
  loads.force = q * kArmChord * span * (lift_share * kCl * lift_hat + kCd * drag_hat);
  const Eigen::Vector3d pitching = q * kArmChord * kArmChord * span * kCm * kSpan;
  loads.torque = r.cross(loads.force) + pitching;
  return loads;
}

// A handful of operations on numbers of order 1-100: their rounding is below 1e-14 of the
// loads' size, which 1e-12 bounds with room; a factor or a sign wrong moves them by tens of %.
void ExpectLoadsMatch(const AerodynamicLoads<double>& code, const HandLoads& hand,
                      const char* what) {
  const double scale = hand.force.norm() + hand.torque.norm() / kArmLength;
  EXPECT_LT((code.force_body - hand.force).norm(), 1e-12 * scale)
      << what << "\n code " << code.force_body.transpose() << "\n hand " << hand.force.transpose();
  EXPECT_LT((code.torque_body - hand.torque).norm(), 1e-12 * scale * kArmLength)
      << what << "\n code " << code.torque_body.transpose() << "\n hand "
      << hand.torque.transpose();
}

// Lift, drag, the pitching moment (its axis and its chord squared), the rolling and pitching
// moments of the force about G, and the spin torque, each against the hand computation, in
// translation, in spin with roll and pitch rates, in reversed flow and through the wake.
TEST(BladeElement, OneStationsLoadsAreTheHandComputedOnes) {
  const BladeElementAerodynamics blade({OneArm()}, ConstantSectionWithMoment(), kAirDensity, 1,
                                       0.25, 1, false);
  ASSERT_EQ(blade.stations().size(), 1u);
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  struct Case {
    const char* what;
    Eigen::Vector3d v, omega;
    double inflow_uniform;
    Eigen::Vector3d inflow_gradient;
  };
  const Case cases[] = {
      {"forward and down: the air from ahead and below", {0.0, 20.0, -3.0}, none, 0.0, none},
      {"forward and up", {1.0, 15.0, 4.0}, none, 0.0, none},
      {"backward: reversed flow", {0.0, -12.0, 1.0}, none, 0.0, none},
      {"spinning, rolling and pitching", none, {1.5, -2.0, 50.0}, 0.0, none},
      {"spinning through the wake", {3.0, 2.0, -1.0}, {0.0, 0.0, 45.0}, 1.5, {2.0, -1.0, 0.0}},
  };
  for (const Case& c : cases) {
    InducedInflow<double> inflow;
    inflow.uniform = c.inflow_uniform;
    inflow.gradient_body = c.inflow_gradient;
    ExpectLoadsMatch(blade.Loads<double>(c.v, c.omega, inflow),
                     ByHand(c.v, c.omega, c.inflow_uniform, c.inflow_gradient, 1.0), c.what);
  }
  // The spin torque of an arm advancing into still air opposes the spin (drag), and with lift
  // and drag alone it is r x F's z-component: checked above; here its sign, independently.
  const Eigen::Vector3d spin(0.0, 0.0, 50.0);
  EXPECT_LT(blade.Loads<double>(none, spin).torque_body.z(), 0.0);
}

// With the tip loss, the lift (not the drag, nor the pitching moment) is Prandtl's lifting-line
// share for the elliptic loading of a wing of aspect ratio A (Anderson, Fundamentals of
// Aerodynamics, §5.3: a = a0 / (1 + a0 / (pi A)) with the thin-aerofoil slope a0 = 2 pi), for the
// arm as half of a wing of span 2 L and chord c: A = 2 L / c = 12, a share of 6/7.
TEST(BladeElement, TheTipLossIsTheLiftingLinesShareOfTheLift) {
  const BladeElementAerodynamics blade({OneArm()}, ConstantSectionWithMoment(), kAirDensity, 1,
                                       0.25, 1, true);
  const double a0 = 2.0 * kPi;
  const double aspect_ratio = 2.0 * kArmLength / kArmChord;
  const double share = (a0 / (1.0 + a0 / (kPi * aspect_ratio))) / a0;
  // A few operations on numbers of order 1-40: a few ulp of 6/7.
  ASSERT_NEAR(share, 6.0 / 7.0, 1e-15);
  const Eigen::Vector3d v(0.0, 20.0, -3.0), omega(0.5, 0.0, 30.0);
  ExpectLoadsMatch(blade.Loads<double>(v, omega),
                   ByHand(v, omega, 0.0, Eigen::Vector3d::Zero(), share), "with the tip loss");
}

std::vector<AirfoilPolarSpec> EveryPolarKind() {
  std::vector<AirfoilPolarSpec> specs;
  for (PolarKind kind : {PolarKind::kConstant, PolarKind::kFlatPlate, PolarKind::kAzuma2004}) {
    AirfoilPolarSpec spec;
    spec.kind = kind;
    specs.push_back(spec);
  }
  specs.push_back(testing::AzumaVShapeProblem().aerodynamics.polar);  // hess
  return specs;
}

// Reversed flow on the retreating arm, stalled and attached stations, an inflow with a gradient,
// and the tip loss: every branch of the station loop in one state.
const Eigen::Vector3d kLoadsV(12, 3, -2), kLoadsOmega(4, -6, 63);
InducedInflow<double> LoadsInflow() {
  InducedInflow<double> inflow;
  inflow.uniform = 0.8;
  inflow.gradient_body = Eigen::Vector3d(1.5, -0.7, 0.0);
  return inflow;
}

TEST(BladeElement, TheStationLoopIsThePlainSumOverStations) {
  const Planform planform(testing::AzumaVShapeProblem().boomerang);
  for (const AirfoilPolarSpec& spec : EveryPolarKind()) {
    for (int stations : {1, 8, 40}) {  // 40: more than one block of the loop
      const BladeElementAerodynamics blade(planform.strips(), AirfoilPolar(spec), 1.225, stations,
                                           0.25, 1, true);
      const AerodynamicLoads<double> a = blade.Loads<double>(kLoadsV, kLoadsOmega, LoadsInflow());
      const AerodynamicLoads<double> b = PlainSum(blade, kLoadsV, kLoadsOmega, LoadsInflow());
      // Sums of up to 80 terms in another order, and alpha rounded otherwise: 1e-13.
      const double scale = b.force_body.norm() + b.torque_body.norm();
      EXPECT_LT((a.force_body - b.force_body).norm(), 1e-13 * scale) << ToString(spec.kind);
      EXPECT_LT((a.torque_body - b.torque_body).norm(), 1e-13 * scale) << ToString(spec.kind);
    }
  }
}

// The loads' Jacobian with respect to their ten inputs (what a ceres::Jet's derivatives are
// made of) against central differences. The loads are smooth in the inputs except where a
// station crosses a table row or a join of the hess polar (C^0 and C^1 there): a step h = 1e-6
// crosses none in this state, so the differences carry truncation h^2 |F'''| / 6 and rounding
// 1e-16 |F| / h, both below 1e-8 for loads of order 1-100 N per unit input: 1e-6 (1 + |J|).
TEST(BladeElement, TheLoadsJacobianMatchesCentralDifferences) {
  const Planform planform(testing::AzumaVShapeProblem().boomerang);
  for (const AirfoilPolarSpec& spec : EveryPolarKind()) {
    const BladeElementAerodynamics blade(planform.strips(), AirfoilPolar(spec), 1.225, 8, 0.25, 1,
                                         true);
    const InducedInflow<double> inflow = LoadsInflow();
    BladeLoadInputs in = {{kLoadsV(0), kLoadsV(1), kLoadsV(2)},
                          {kLoadsOmega(0), kLoadsOmega(1), kLoadsOmega(2)},
                          inflow.uniform,
                          {inflow.gradient_body(0), inflow.gradient_body(1), 0.0}};
    BladeLoadJacobian jacobian;
    const AerodynamicLoads<double> value = blade.LoadsAndJacobian(in, &jacobian);
    const AerodynamicLoads<double> plain = blade.Loads(in);
    EXPECT_EQ(value.force_body, plain.force_body);
    EXPECT_EQ(value.torque_body, plain.torque_body);
    double* entries[kBladeLoadInputs] = {&in.v_air_body[0],           &in.v_air_body[1],
                                         &in.v_air_body[2],           &in.omega_body[0],
                                         &in.omega_body[1],           &in.omega_body[2],
                                         &in.inflow_uniform,          &in.inflow_gradient_body[0],
                                         &in.inflow_gradient_body[1], &in.inflow_gradient_body[2]};
    const double h = 1e-6;
    for (int j = 0; j < kBladeLoadInputs; ++j) {
      const double x = *entries[j];
      *entries[j] = x + h;
      const AerodynamicLoads<double> plus = blade.Loads(in);
      *entries[j] = x - h;
      const AerodynamicLoads<double> minus = blade.Loads(in);
      *entries[j] = x;
      for (int i = 0; i < 6; ++i) {
        const double numeric = ((i < 3 ? plus.force_body(i) : plus.torque_body(i - 3)) -
                                (i < 3 ? minus.force_body(i) : minus.torque_body(i - 3))) /
                               (2 * h);
        // The bound derived in the heading comment: truncation and rounding below 1e-8.
        EXPECT_NEAR(jacobian(i, j), numeric, 1e-6 * (1.0 + std::abs(numeric)))
            << ToString(spec.kind) << " load " << i << " input " << j;
      }
    }
  }
}

// Global error bound of an error-controlled run: each accepted step commits at most the
// tolerance relative to the state's size (1 + |x|), and these add up over the steps.
double GlobalErrorBound(const FlightResult& r, double tolerance, double state_size) {
  return static_cast<double>(r.steps) * tolerance * (1.0 + state_size);
}

// A mirrored left-handed boomerang thrown the mirrored way (azimuth -psi; layover, spin phase and
// pitch keep their meaning on the other hand) flies the mirrored path. The arms are unequal,
// tapered, coned and pitched so that no symmetry of the shape hides a mistake.
TEST(BladeElement, AMirroredLeftHandedBoomerangFliesTheMirroredPath) {
  Problem right = testing::AzumaVShapeProblem();
  right.boomerang.planform = PlanformKind::kArms;
  right.boomerang.mass.reset();
  right.boomerang.areal_density = 4.0;
  // The second arm starts 6 cm out along its direction, clear of the first (arms may not
  // overlap).
  right.boomerang.arms = {
      {{0.0, 0.0}, DegreesToRadians(-55.0), 0.30, 0.05, 0.04, DegreesToRadians(2.0), 0.0},
      {0.06 * Eigen::Vector2d(std::cos(DegreesToRadians(62.0)), std::sin(DegreesToRadians(62.0))),
       DegreesToRadians(62.0), 0.26, 0.05, 0.035, 0.0, DegreesToRadians(3.0)}};
  right.throw_parameters.azimuth = DegreesToRadians(20.0);
  right.throw_parameters.spin_phase = DegreesToRadians(30.0);
  right.throw_parameters.pitch = DegreesToRadians(2.0);
  right.simulation.integrator_tolerance = 1e-10;
  right.simulation.max_time = 3.0;
  Problem left = right;
  left.boomerang.handedness = Handedness::kLeft;
  left.throw_parameters.azimuth = -right.throw_parameters.azimuth;
  const FlightResult a = Simulate(right);
  const FlightResult b = Simulate(left);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  const double bound = GlobalErrorBound(a, 1e-10, 30.0) + GlobalErrorBound(b, 1e-10, 30.0);
  // The spin's own size (|omega_3| up to about 80 rad/s) in the same bound.
  const double spin_bound = GlobalErrorBound(a, 1e-10, 80.0) + GlobalErrorBound(b, 1e-10, 80.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const Eigen::Vector3d pa = PositionInertial(a.samples[k].state);
    const Eigen::Vector3d pb = PositionInertial(b.samples[k].state);
    worst = std::max(worst, (pb - Eigen::Vector3d(pa.x(), -pa.y(), pa.z())).norm());
    // The spin turns the other way.
    EXPECT_NEAR(OmegaBody(b.samples[k].state)(2), -OmegaBody(a.samples[k].state)(2), spin_bound);
  }
  EXPECT_LT(worst, bound);
  EXPECT_GT(a.max_range, 5.0);  // it flew somewhere worth mirroring
}

// In a steady uniform wind W, a throw from the ground is the same flight as the throw by a
// thrower drifting with the air, seen from the ground: P_wind(t) = P_calm(t) + W t with the calm
// flight released at V0 - W. Every model sees only the air-relative velocity, so it holds for
// each.
TEST(BladeElement, ASteadyWindIsAThrowerMovingWithTheAir) {
  for (AerodynamicModel model :
       {AerodynamicModel::kPaper, AerodynamicModel::kBladeElement, AerodynamicModel::kAveraged}) {
    Problem windy = model == AerodynamicModel::kPaper ? testing::PaperStandardProblem()
                                                      : testing::AzumaVShapeProblem();
    windy.aerodynamics.model = model;
    windy.environment.wind_speed = 3.0;
    windy.environment.wind_from = DegreesToRadians(40.0);
    windy.simulation.integrator_tolerance = 1e-10;
    windy.simulation.max_time = 3.0;
    const Eigen::Vector3d wind = windy.environment.WindVelocityInertial();
    const FlightResult a = Simulate(windy);

    Problem calm = windy;
    calm.environment.wind_speed = 0.0;
    const BoomerangDynamics dynamics(calm.boomerang, calm.aerodynamics, calm.environment);
    StateVector<double> x0 = InitialState(calm.throw_parameters, calm.boomerang.handedness);
    VelocityInertial(x0) -= wind;
    FlightIntegrator<double> integrator(dynamics, calm.CatchPoint(), calm.simulation, {});
    const FlightResult b = integrator.Run(x0).result;

    const std::size_t n = std::min(a.samples.size(), b.samples.size());
    ASSERT_GT(n, 100u);
    const double bound = GlobalErrorBound(a, 1e-10, 30.0) + GlobalErrorBound(b, 1e-10, 30.0);
    double worst = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = a.samples[k].time;
      worst = std::max(worst, (PositionInertial(a.samples[k].state) -
                               (PositionInertial(b.samples[k].state) + wind * t))
                                  .norm());
    }
    EXPECT_LT(worst, bound) << static_cast<int>(model);
  }
}

// The averaged model against the resolved blade elements on a three-bladed boomerang (isotropic
// in-plane inertia, where the gyroscope of docs/physics.md §10 is exact). First-order averaging
// leaves an error of order epsilon = |omega_transverse| / |omega_3|, the ratio of the slow
// (precession) to the fast (spin) rate, per unit of path flown: the positions must agree to
// 2 epsilon times the path length at every sample, epsilon taken as its largest value along the
// resolved flight.
TEST(BladeElement, AveragedFollowsResolvedToFirstOrderInThePrecessionOverSpinRatio) {
  Problem resolved = testing::AzumaVShapeProblem();
  resolved.boomerang.planform = PlanformKind::kTriBlade;
  resolved.boomerang.arm_length = 0.25;
  resolved.boomerang.arm_width = 0.045;
  resolved.boomerang.mass = 0.110;
  resolved.throw_parameters.speed = 22.0;
  resolved.simulation.max_time = 1.2;
  // The averaged model has no induced inflow (its loads are tabulated without a wake): the resolved
  // flight leaves it out too, so that the gap measured is the averaging's alone.
  resolved.aerodynamics.inflow = InflowModel::kNone;
  Problem averaged = resolved;
  averaged.aerodynamics.model = AerodynamicModel::kAveraged;
  averaged.aerodynamics.averaged_phases = 12;
  const FlightResult a = Simulate(resolved), b = Simulate(averaged);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double epsilon = 0.0;
  for (const FlightSample& s : a.samples) {
    const Eigen::Vector3d w = OmegaBody(s.state);
    epsilon = std::max(epsilon, w.head<2>().norm() / std::abs(w(2)));
  }
  ASSERT_LT(epsilon, 0.2) << "the spin must dominate for averaging to apply";
  double path = 0.0;
  for (std::size_t k = 1; k < a.samples.size(); ++k) {
    path +=
        (PositionInertial(a.samples[k].state) - PositionInertial(a.samples[k - 1].state)).norm();
    const double gap =
        (PositionInertial(a.samples[k].state) - PositionInertial(b.samples[k].state)).norm();
    EXPECT_LT(gap, 2.0 * epsilon * path) << "t = " << a.samples[k].time;
  }
  // And it needs far fewer steps: it does not follow the spin.
  EXPECT_LT(b.steps * 10, a.steps);
}

TEST(Wind, PowerLawGrowsWithHeightFromTheReferenceValue) {
  Environment e;
  e.wind_speed = 4.0;
  e.wind_from = DegreesToRadians(90.0);
  e.wind_profile = WindProfile::kPowerLaw;
  e.wind_reference_height = 10.0;
  e.wind_exponent = 0.14;
  const Eigen::Vector3d reference = e.WindVelocityInertial();
  // A power and a few products of numbers of order 1-4: rounding of a few ulp, below 1e-15 of 4 m/s
  // at the reference height (where the power is exactly 1) and 1e-14 elsewhere.
  EXPECT_NEAR((e.WindVelocityAt(10.0) - reference).norm(), 0.0, 1e-15);
  EXPECT_NEAR(e.WindVelocityAt(2.0).norm(), 4.0 * std::pow(0.2, 0.14), 1e-14);
  EXPECT_NEAR(e.WindVelocityAt(20.0).norm(), 4.0 * std::pow(2.0, 0.14), 1e-14);
  // Held below kMinWindHeight, and blowing from +Y towards -Y.
  EXPECT_EQ(e.WindVelocityAt(0.01), e.WindVelocityAt(Environment::kMinWindHeight));
  EXPECT_LT(e.WindVelocityAt(2.0).y(), 0.0);
  e.wind_profile = WindProfile::kUniform;
  EXPECT_EQ(e.WindVelocityAt(25.0), reference);
}

// The dynamics feed each state the wind at its own height: under the power law, a state at
// height z carries the loads of a uniform wind equal to W(z).
TEST(Wind, TheDynamicsSeeTheWindAtTheBoomerangsHeight) {
  Problem law = testing::AzumaVShapeProblem();
  law.environment.wind_speed = 3.0;
  law.environment.wind_from = DegreesToRadians(30.0);
  law.environment.wind_profile = WindProfile::kPowerLaw;
  StateVector<double> x = InitialState(law.throw_parameters);
  for (double height : {0.5, 1.5, 7.0, 25.0}) {
    PositionInertial(x).z() = height;
    Problem uniform = law;
    uniform.environment.wind_profile = WindProfile::kUniform;
    uniform.environment.wind_speed = law.environment.WindVelocityAt(height).norm();
    const AerodynamicLoads<double> a =
        BoomerangDynamics(law.boomerang, law.aerodynamics, law.environment).Loads(x);
    const AerodynamicLoads<double> b =
        BoomerangDynamics(uniform.boomerang, uniform.aerodynamics, uniform.environment).Loads(x);
    EXPECT_LT((a.force_body - b.force_body).norm(), 1e-13 * a.force_body.norm()) << height;
    EXPECT_LT((a.torque_body - b.torque_body).norm(), 1e-13 * a.torque_body.norm()) << height;
  }
}

}  // namespace
}  // namespace boomerang
