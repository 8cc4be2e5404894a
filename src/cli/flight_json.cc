#include "cli/flight_json.h"

#include "boomerang/body/planform.h"
#include "boomerang/body/two_wing_geometry.h"
#include "boomerang/core/units.h"
#include "boomerang/flight/energy_check.h"

namespace boomerang::cli {
namespace {

nlohmann::ordered_json Vector(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

}  // namespace

nlohmann::ordered_json FlightSummaryJson(const Problem& problem, const FlightResult& flight) {
  const Planform planform(problem.boomerang);
  nlohmann::ordered_json j;
  j["planform"] = std::string(ToString(problem.boomerang.planform));
  j["handedness"] = problem.boomerang.handedness == Handedness::kRight ? "right" : "left";
  j["mass"] = planform.mass();
  // b of model.md [1]: only the two-wing boomerang has it.
  if (problem.boomerang.planform == PlanformKind::kTwoWing) {
    j["cg_offset"] = TwoWingGeometry(problem.boomerang).cg_offset();
  }
  j["centre_of_gravity_planform"] = Vector(planform.centre_of_gravity_planform());
  nlohmann::ordered_json inertia = nlohmann::ordered_json::array();
  for (int r = 0; r < 3; ++r) {
    inertia.push_back({planform.inertia_body()(r, 0), planform.inertia_body()(r, 1),
                       planform.inertia_body()(r, 2)});
  }
  j["inertia"] = inertia;
  j["flight_time"] = flight.flight_time;
  j["max_height"] = flight.max_height;
  j["max_range"] = flight.max_range;
  j["outbound_range"] = flight.outbound_range;
  j["end_reason"] = std::string(ToString(flight.end_reason));
  j["message"] = flight.Message();
  j["catch_point"] = Vector(problem.CatchPoint());
  const ReturnPoint& rp = flight.return_point;
  j["return"] = {{"kind", std::string(ToString(rp.kind))},
                 {"time", rp.time},
                 {"point", Vector(rp.position)},
                 {"miss_vector", Vector(rp.miss_vector)},
                 {"miss_distance", rp.miss_distance},
                 {"speed", rp.ground_speed},
                 {"airspeed", rp.airspeed}};
  j["landing_point"] = flight.landing_point ? Vector(*flight.landing_point) : nullptr;
  const MechanicalEnergy& e = flight.energy;
  j["energy"] = {{"initial_j", e.initial},
                 {"final_j", e.final},
                 {"max_j", e.max},
                 {"max_time_s", e.max_time},
                 {"warning", EnergyWarning(problem, flight)}};
  j["steps"] = {{"accepted", flight.steps},
                {"rejected", flight.rejected_steps},
                {"rhs_evaluations", flight.rhs_evaluations}};
  return j;
}

nlohmann::ordered_json ThrowJson(const ThrowParameters& t) {
  nlohmann::ordered_json j;
  j["release_height"] = t.release_height;
  j["speed"] = t.speed;
  j["elevation_deg"] = RadiansToDegrees(t.elevation);
  j["azimuth_deg"] = RadiansToDegrees(t.azimuth);
  if (t.attitude_zxz) {
    j["attitude_zxz_deg"] = {RadiansToDegrees((*t.attitude_zxz)(0)),
                             RadiansToDegrees((*t.attitude_zxz)(1)),
                             RadiansToDegrees((*t.attitude_zxz)(2))};
  } else {
    j["layover_deg"] = RadiansToDegrees(t.layover);
    j["spin_phase_deg"] = RadiansToDegrees(t.spin_phase);
    j["pitch_deg"] = RadiansToDegrees(t.pitch);
  }
  j["spin_rev_per_s"] = RadPerSecondToRevPerSecond(t.spin_rate);
  return j;
}

nlohmann::ordered_json BoundContactsJson(const std::vector<BoundContact>& contacts) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const BoundContact& c : contacts) {
    j.push_back({{"parameter", std::string(ThrowParameterKey(c.parameter))},
                 {"bound", c.upper ? "upper" : "lower"}});
  }
  return j;
}

nlohmann::ordered_json OptimizationJson(const OptimizationSummary& s) {
  nlohmann::ordered_json j;
  j["throw"] = ThrowJson(s.best_throw);
  j["at_bounds"] = BoundContactsJson(BoundContacts(s.problem.optimization, s.best_throw));
  j["miss_distance"] = s.miss_distance;
  j["converged"] = s.IsConverged();
  j["flight"] = FlightSummaryJson(s.problem, s.flight);
  j["constraint_violations"] = s.constraint_violations;
  j["termination"] = {{"type", std::string(ToString(s.termination_type))},
                      {"message", s.message},
                      {"global", s.global_termination},
                      {"local", s.local_termination}};
  j["evaluations"] = {{"global", s.global_evaluations}, {"local", s.local_evaluations}};
  nlohmann::ordered_json history = nlohmann::ordered_json::array();
  for (const MissHistoryEntry& h : s.history) {
    history.push_back(
        {{"stage", ToString(h.stage)}, {"evaluation", h.evaluation}, {"best_miss", h.best_miss}});
  }
  j["history"] = history;
  j["wall_time_s"] = s.wall_time_s;
  j["time_limit_reached"] = s.time_limit_reached;
  // Not num_threads itself: the JSON is the same for any thread count (docs/reliability.md).
  j["threads_refused"] = s.threads_refused;
  return j;
}

}  // namespace boomerang::cli
