#include "cli/flight_json.h"

#include "boomerang/two_wing_geometry.h"

namespace boomerang::cli {
namespace {

nlohmann::ordered_json Vector(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

}  // namespace

nlohmann::ordered_json FlightSummaryJson(const Problem& problem, const FlightResult& flight) {
  const TwoWingGeometry geometry(problem.boomerang);
  nlohmann::ordered_json j;
  j["mass"] = geometry.mass();
  j["cg_offset"] = geometry.cg_offset();
  nlohmann::ordered_json inertia = nlohmann::ordered_json::array();
  for (int r = 0; r < 3; ++r) {
    inertia.push_back({geometry.inertia_body()(r, 0), geometry.inertia_body()(r, 1),
                       geometry.inertia_body()(r, 2)});
  }
  j["inertia"] = inertia;
  j["flight_time"] = flight.flight_time;
  j["max_height"] = flight.max_height;
  j["max_range"] = flight.max_range;
  j["outbound_range"] = flight.outbound_range;
  j["end_reason"] = std::string(ToString(flight.end_reason));
  j["message"] = flight.message;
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
  j["steps"] = {{"accepted", flight.steps},
                {"rejected", flight.rejected_steps},
                {"rhs_evaluations", flight.rhs_evaluations}};
  return j;
}

}  // namespace boomerang::cli
