#include "boomerang/flight/boomerang_dynamics.h"

#include <fmt/format.h>

#include <Eigen/LU>  // inverse
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "boomerang/body/two_wing_geometry.h"

namespace boomerang {
namespace {

// Everything the averaged load table is built from: the boomerang's shape, the aerodynamics (the
// polar, the stations, the load line, the phases, the tip loss, the scales) and the air's
// density, compared field by field by their defaulted operator==, so that a setting added to any
// of them joins the key by itself. The key is wider than the table's inputs (the shape's mass,
// the inflow model), which costs at worst a table built again, never a wrong one.
struct TableKey {
  BoomerangShape shape;
  AerodynamicsConfig aerodynamics;
  double air_density = 0.0;
  bool operator==(const TableKey&) const = default;
};

// The blade elements of the blade-element model (phases 1) or the averaged model's phase copies.
BladeElementAerodynamics BladesOf(const Planform& planform, const AerodynamicsConfig& a,
                                  double air_density, int phases) {
  return BladeElementAerodynamics(planform.strips(), AirfoilPolar(a.polar), air_density,
                                  a.stations_per_arm, a.load_line_chord_fraction, phases,
                                  a.tip_loss, SectionScales<double>{a.lift_scale, a.drag_scale});
}

BladeElementAerodynamics AveragedBladesOf(const Planform& planform, const AerodynamicsConfig& a,
                                          double air_density) {
  return BladesOf(planform, a, air_density, a.averaged_phases);
}

}  // namespace

std::shared_ptr<const AveragedLoadTable> SharedAveragedLoadTable(
    const BoomerangShape& shape, const AerodynamicsConfig& aerodynamics, double air_density) {
  // A few recent tables, so that a dispersion or a robust objective builds one table, not one per
  // sample; keys compare exactly, so a table is only ever reused for identical inputs.
  static std::mutex mutex;
  static std::vector<std::pair<TableKey, std::shared_ptr<const AveragedLoadTable>>> cache;
  constexpr std::size_t kCachedTables = 4;
  TableKey key{shape, aerodynamics, air_density};
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [cached_key, table] : cache) {
      if (cached_key == key) return table;
    }
  }
  // Built outside the lock, from the key's own inputs (so a table always matches its key): two
  // threads may build the same table once each, never wait long.
  const Planform planform(shape);
  const BladeElementAerodynamics averaged_blades =
      AveragedBladesOf(planform, aerodynamics, air_density);
  auto table = std::make_shared<const AveragedLoadTable>(averaged_blades, planform.tip_radius(),
                                                         planform.spin_sign());
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= kCachedTables) cache.erase(cache.begin());
  cache.emplace_back(std::move(key), table);
  return table;
}

bool BoomerangDynamics::IsValid(const BoomerangShape& shape, const AerodynamicsConfig& a,
                                std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!Planform::IsValid(shape, error)) return false;
  if (!AreValidSectionScales(a.lift_scale, a.drag_scale)) {
    return fail("lift_scale and drag_scale must be finite and at least 0");
  }
  if (a.model == AerodynamicModel::kPaper) {
    if (shape.planform != PlanformKind::kTwoWing) {
      return fail(
          "the paper model describes the two-wing boomerang only; use model = \"blade_element\" "
          "or \"averaged\" for other planforms");
    }
    if (shape.handedness != Handedness::kRight) {
      return fail(
          "the paper model is written for a right-handed boomerang; use model = "
          "\"blade_element\" or \"averaged\" for a left-handed one");
    }
    if (!std::isfinite(a.lift_coefficient) || !std::isfinite(a.drag_coefficient)) {
      return fail("aerodynamic coefficients must be finite");
    }
    // Only the paper's drag reference area l e uses the thickness: a blade-element boomerang
    // may have a chord of a few millimetres whatever the (unused) thickness.
    if (shape.thickness >= shape.arm_width) {
      return fail(fmt::format("thickness {} m must be smaller than arm_width {} m", shape.thickness,
                              shape.arm_width));
    }
    return true;
  }
  if (!boomerang::IsValid(a.polar, error)) return false;
  if (a.stations_per_arm < 1 || a.stations_per_arm > 256) {
    return fail("stations_per_arm must be in [1, 256]");
  }
  // Fewer than 3 phases is no average of a boomerang's loads (they have every harmonic).
  if (a.averaged_phases < 3 || a.averaged_phases > 256) {
    return fail("averaged_phases must be in [3, 256]");
  }
  if (!(a.load_line_chord_fraction >= 0.0 && a.load_line_chord_fraction <= 1.0)) {
    return fail("load_line_chord_fraction must be in [0, 1]");
  }
  return true;
}

BoomerangDynamics::BoomerangDynamics(const BoomerangShape& shape,
                                     const AerodynamicsConfig& aerodynamics,
                                     const Environment& environment)
    : model_(aerodynamics.model),
      inflow_model_(aerodynamics.inflow),
      planform_(shape),
      environment_(environment),
      pitt_peters_disc_(planform_.tip_radius(), environment.air_density) {
  parameters_.mass = planform_.mass();
  parameters_.inertia_body = planform_.inertia_body();
  parameters_.gravity = environment.gravity;
  parameters_.wind_speed = environment.wind_speed;
  parameters_.wind_from = environment.wind_from;
  parameters_.lift_scale = aerodynamics.lift_scale;
  parameters_.drag_scale = aerodynamics.drag_scale;
  terms_ = DynamicsTermsOf<double>(parameters_, environment);
  std::string error;
  if (!IsValid(shape, aerodynamics, &error)) {
    throw std::invalid_argument("BoomerangDynamics: " + error);
  }
  if (model_ == AerodynamicModel::kPaper) {
    paper_.emplace(TwoWingGeometry(shape), aerodynamics, environment.air_density);
  } else {
    blade_.emplace(
        BladesOf(planform_, aerodynamics, environment.air_density,
                 model_ == AerodynamicModel::kAveraged ? aerodynamics.averaged_phases : 1));
    if (model_ == AerodynamicModel::kAveraged) {
      averaged_table_ = SharedAveragedLoadTable(shape, aerodynamics, environment.air_density);
    }
  }
}

void BoomerangDynamics::CheckParameters(const ModelParameters<double>& p, bool free_scales) const {
  std::string why;
  if (!(std::isfinite(p.mass) && p.mass > 0.0)) {
    why = "the mass must be positive and finite";
  } else if (!Planform::IsRigidBodyInertia(p.inertia_body, &why)) {
    why = "the inertia: " + why;
  } else if (!(std::isfinite(p.gravity) && p.gravity >= 0.0)) {
    why = "gravity must be finite and at least 0";
  } else if (!std::isfinite(p.wind_speed) || !std::isfinite(p.wind_from)) {
    why = "the wind must be finite";
  } else if (!AreValidSectionScales(p.lift_scale, p.drag_scale)) {
    why = "lift_scale and drag_scale must be finite and at least 0";
  } else if (model_ == AerodynamicModel::kAveraged &&
             (free_scales || p.lift_scale != parameters_.lift_scale ||
              p.drag_scale != parameters_.drag_scale)) {
    why =
        "the averaged model's load table is built with its own section scales: they can be "
        "neither changed nor freed (use the blade_element model)";
  }
  if (!why.empty()) throw std::invalid_argument("BoomerangDynamicsWith: " + why);
}

double BoomerangDynamics::KineticEnergy(const StateVector<double>& x) const {
  return KineticEnergyWith(x, terms_);
}

double BoomerangDynamics::MechanicalEnergy(const StateVector<double>& x) const {
  return MechanicalEnergyWith(x, terms_);
}

double BoomerangDynamics::KineticEnergyWith(const StateVector<double>& x,
                                            const DynamicsTerms<double>& m) const {
  const Eigen::Vector3d v = VelocityInertial(x);
  const Eigen::Vector3d w = OmegaBody(x);
  return 0.5 * m.mass * v.squaredNorm() + 0.5 * w.dot(m.inertia * w);
}

double BoomerangDynamics::MechanicalEnergyWith(const StateVector<double>& x,
                                               const DynamicsTerms<double>& m) const {
  return KineticEnergyWith(x, m) + m.mass * m.gravity * PositionInertial(x)(2);
}

Eigen::Vector3d BoomerangDynamics::AngularMomentumInertial(const StateVector<double>& x) const {
  const Quaternion4<double> q = AttitudeQuaternion(x);
  const Eigen::Matrix3d r_bi = RotationBodyFromInertial<double>(q / q.norm());
  const Eigen::Vector3d w = OmegaBody(x);
  return r_bi.transpose() * (terms_.inertia * w);
}

}  // namespace boomerang
