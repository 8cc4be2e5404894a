#include "boomerang/aero/averaged_load_table.h"

#include <stdexcept>

namespace boomerang {

AveragedLoadTable::AveragedLoadTable(const BladeElementAerodynamics& averaged, double tip_radius,
                                     double spin_sign, int advance_nodes, int inflow_nodes)
    : tip_radius_(tip_radius),
      spin_sign_(spin_sign),
      advance_nodes_(advance_nodes),
      inflow_nodes_(inflow_nodes),
      advance_step_(2.0 * kHalfPi / (advance_nodes - 1)),
      inflow_step_(2.0 * kHalfPi / (inflow_nodes - 1)) {
  if (!(tip_radius > 0.0) || advance_nodes < 4 || inflow_nodes < 4) {
    throw std::invalid_argument("AveragedLoadTable: needs R > 0 and at least 4 nodes a side");
  }
  // The rate derivatives by central differences at a step small against the unit tip speed
  // (the loads are smooth in (p, q) there: the average is over a whole revolution).
  const double h = 1e-4 / tip_radius;
  values_.resize(static_cast<std::size_t>(advance_nodes) * inflow_nodes);
  for (int ia = 0; ia < advance_nodes; ++ia) {
    const double a = ia * advance_step_;
    for (int ib = 0; ib < inflow_nodes; ++ib) {
      const double b = -kHalfPi + ib * inflow_step_;
      // The node's state at q = 1: V = (cos b sin a, 0, sin b), s r R = cos b cos a.
      const Eigen::Vector3d v(std::cos(b) * std::sin(a), 0.0, std::sin(b));
      const double spin = spin_sign * std::cos(b) * std::cos(a) / tip_radius;
      const AerodynamicLoads<double> at_rest =
          averaged.Loads<double>(v, Eigen::Vector3d(0.0, 0.0, spin));
      std::array<double, kValues>& out = values_[ia * inflow_nodes + ib];
      for (int k = 0; k < 3; ++k) {
        out[k] = at_rest.force_body(k);
        out[3 + k] = at_rest.torque_body(k);
      }
      for (int rate = 0; rate < 2; ++rate) {
        Eigen::Vector3d plus(0.0, 0.0, spin), minus(0.0, 0.0, spin);
        plus(rate) += h;
        minus(rate) -= h;
        const AerodynamicLoads<double> up = averaged.Loads<double>(v, plus);
        const AerodynamicLoads<double> down = averaged.Loads<double>(v, minus);
        for (int k = 0; k < 3; ++k) {
          out[6 + 6 * rate + k] = (up.force_body(k) - down.force_body(k)) / (2.0 * h);
          out[9 + 6 * rate + k] = (up.torque_body(k) - down.torque_body(k)) / (2.0 * h);
        }
      }
    }
  }
}

}  // namespace boomerang
