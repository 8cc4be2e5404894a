#include "boomerang/flight/return_point_shift.h"

#include "boomerang/flight/flight_result.h"
#include "boomerang/flight/simulation.h"

namespace boomerang {

FlightRunOptions ReturnPointOnly(const StopCondition& stop) {
  FlightRunOptions run;
  run.record_samples = false;
  run.stop_at_return = true;
  run.stop = stop;
  return run;
}

ReturnPointShift FlyReturnPointShift(const Problem& plus, const Problem& minus,
                                     const StopCondition& stop) {
  const FlightResult p = Simulate(plus, ReturnPointOnly(stop));
  const FlightResult m = Simulate(minus, ReturnPointOnly(stop));
  ReturnPointShift s;
  s.shift = p.return_point.position - m.return_point.position;
  s.plus_kind = p.return_point.kind;
  s.minus_kind = m.return_point.kind;
  s.physical = p.IsPhysical() && m.IsPhysical();
  s.stopped = p.WasStopped() || m.WasStopped();
  return s;
}

}  // namespace boomerang
