// The benchmarks' reference for the blade elements' loads (issue 13): the same loads as
// BladeElementAerodynamics::Loads, written as one plain loop over plain arrays with nothing
// around it, so that the library's right-hand side can be priced against the bare arithmetic in
// the same run (docs/performance.md).
#ifndef BOOMERANG_BENCH_REFERENCE_LOADS_H_
#define BOOMERANG_BENCH_REFERENCE_LOADS_H_

#include <vector>

#include "boomerang/aero/blade_element_aerodynamics.h"

namespace boomerang::bench {

// The stations and the section table, one array per quantity; the table's lookup grid is the
// library's (section_polars.h), so both find the same rows.
struct ReferenceStations {
  int count = 0;
  std::vector<double> x, y, z, cx, cy, cz, nx, ny, nz, ax, ay, az, force, moment, lift;
  const IndexedPolarTable* table = nullptr;
};

// Precondition: the blade elements use a table polar (kTable or kAzuma2004) indexed by a grid.
ReferenceStations MakeReferenceStations(const BladeElementAerodynamics& blades,
                                        const IndexedPolarTable& table);

// out = (force, torque) in body axes: v the air velocity, w the body rate, u0 and g the inflow's
// uniform part and gradient, as in BladeLoadInputs.
void ReferenceLoads(const ReferenceStations& s, const double* v, const double* w, double u0,
                    const double* g, double* out);

}  // namespace boomerang::bench

#endif  // BOOMERANG_BENCH_REFERENCE_LOADS_H_
