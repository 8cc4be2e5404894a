// The section's scales (AerodynamicsConfig::lift_scale, drag_scale): every station's C_L and C_D
// multiplied by them, for every polar and for the paper model, so that the loads are affine in
// them; and a scale of 1 changes nothing, to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "boomerang/aero/airfoil_polar.h"
#include "boomerang/aero/blade_element_aerodynamics.h"
#include "boomerang/aero/paper_aerodynamics.h"
#include "boomerang/body/planform.h"
#include "boomerang/body/two_wing_geometry.h"
#include "boomerang/flight/simulation.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// An airspeed with every component and a spin with a roll and a pitch rate, so that stations see
// lift, drag and reversed flow.
const Eigen::Vector3d kAirBody(14.0, -6.0, -2.5);
const Eigen::Vector3d kOmegaBody(1.5, -2.0, 60.0);

BladeElementAerodynamics Blades(const Problem& p, const SectionScales<double>& scales) {
  const Planform planform(p.boomerang);
  return BladeElementAerodynamics(planform.strips(), AirfoilPolar(p.aerodynamics.polar),
                                  p.environment.air_density, 8, 0.25, 1, true, scales);
}

// Affine: F(s_L, s_D) = F(0, 0) + s_L (F(1, 0) - F(0, 0)) + s_D (F(0, 1) - F(0, 0)), to the
// rounding of the sums: each of the four loads is a sum over the 16 stations, rounding by at most
// 16 units in the last place (2.2e-16) of the loads' scale, and the combination adds a few more:
// 4 x 16 + 8 = 72 of them; and F(0, 0) has no force, only the sections' pitching moments.
TEST(SectionScales, TheBladeElementLoadsAreAffineInTheScales) {
  for (PolarKind kind : {PolarKind::kAzuma2004, PolarKind::kHess, PolarKind::kFlatPlate}) {
    Problem p = testing::AzumaVShapeProblem();
    p.aerodynamics.polar.kind = kind;
    const auto loads = [&](double lift, double drag) {
      return Blades(p, {lift, drag}).Loads<double>(kAirBody, kOmegaBody);
    };
    const AerodynamicLoads<double> none = loads(0, 0), l = loads(1, 0), d = loads(0, 1);
    const AerodynamicLoads<double> both = loads(1.3, 0.7);
    EXPECT_EQ(none.force_body, Eigen::Vector3d::Zero()) << ToString(kind);
    const double scale = l.force_body.norm() + d.force_body.norm() + l.torque_body.norm();
    const Eigen::Vector3d force = none.force_body + 1.3 * (l.force_body - none.force_body) +
                                  0.7 * (d.force_body - none.force_body);
    const Eigen::Vector3d torque = none.torque_body + 1.3 * (l.torque_body - none.torque_body) +
                                   0.7 * (d.torque_body - none.torque_body);
    const double rounding = 72.0 * 2.2e-16 * scale;
    EXPECT_LT((both.force_body - force).norm(), rounding) << ToString(kind);
    EXPECT_LT((both.torque_body - torque).norm(), rounding) << ToString(kind);
  }
}

// Scales of 1 are the loads without scales, bit for bit (a product by 1 is exact).
TEST(SectionScales, ScalesOfOneChangeNothing) {
  const Problem p = testing::AzumaVShapeProblem();
  const Planform planform(p.boomerang);
  const BladeElementAerodynamics plain(planform.strips(), AirfoilPolar(p.aerodynamics.polar),
                                       p.environment.air_density, 8, 0.25, 1, true);
  const AerodynamicLoads<double> a = plain.Loads<double>(kAirBody, kOmegaBody);
  const AerodynamicLoads<double> b = Blades(p, {1.0, 1.0}).Loads<double>(kAirBody, kOmegaBody);
  EXPECT_EQ(a.force_body, b.force_body);
  EXPECT_EQ(a.torque_body, b.torque_body);
}

// The paper model's lift is C_L times its integrals and its drag C_D times its own: doubling a
// scale doubles that part exactly (a product by 2 is exact).
TEST(SectionScales, ThePaperModelsLiftAndDragScaleWithThem) {
  const Problem p = testing::PaperStandardProblem();
  const PaperAerodynamics paper(TwoWingGeometry(p.boomerang), p.aerodynamics,
                                p.environment.air_density);
  const AerodynamicLoads<double> one = paper.Loads<double>(kAirBody, kOmegaBody);
  const AerodynamicLoads<double> lift = paper.Loads<double, double>(kAirBody, kOmegaBody, {2, 1});
  const AerodynamicLoads<double> drag = paper.Loads<double, double>(kAirBody, kOmegaBody, {1, 2});
  EXPECT_EQ(lift.force_body(2), 2.0 * one.force_body(2));
  EXPECT_EQ(lift.torque_body.head<2>(), 2.0 * one.torque_body.head<2>());
  EXPECT_EQ(lift.force_body.head<2>(), one.force_body.head<2>());
  EXPECT_EQ(drag.force_body.head<2>(), 2.0 * one.force_body.head<2>());
  EXPECT_EQ(drag.force_body(2), one.force_body(2));
}

// Out of range: refused by the model's validity check, with the keys' names.
TEST(SectionScales, ANegativeOrNonFiniteScaleIsRefused) {
  for (double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    Problem p = testing::AzumaVShapeProblem();
    p.aerodynamics.drag_scale = bad;
    std::string error;
    EXPECT_FALSE(IsValid(p, &error));
    EXPECT_NE(error.find("drag_scale"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace boomerang
