// What a simulated flight produced: why it ended, the summary figures a thrower cares about,
// the return point of model.md §8, and the recorded trajectory.
#ifndef BOOMERANG_FLIGHT_FLIGHT_RESULT_H_
#define BOOMERANG_FLIGHT_FLIGHT_RESULT_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/model/state.h"

namespace boomerang {

enum class FlightEndReason {
  kLanded,               // G reached the ground (Z = 0).
  kReachedMaxTime,       // Still flying at simulation.max_time.
  kStoppedAtReturn,      // Asked to stop at the return point (the optimizer's runs).
  kReleasedBelowGround,  // The release point is at or below the ground: nothing to fly.
  kStepBudgetExhausted,  // simulation.max_steps steps were not enough.
  kStepSizeTooSmall,     // The adaptive step collapsed: the flight is numerically intractable.
  kDeadlinePassed,       // The caller's wall-clock deadline passed (FlightRunOptions::stop).
  kInterrupted,          // The caller's interrupt flag was raised (FlightRunOptions::stop).
  kNonFiniteState,       // The state became NaN, infinite or beyond 1e9 (the integration
                         // diverged).
};
std::string_view ToString(FlightEndReason reason);

// How the return point was found (model.md §8).
enum class ReturnKind {
  kClosestApproach,  // The first closest approach to the catch point after the outbound leg.
  kLandedFirst,      // It landed before coming back: the landing point stands in.
  kEndedFirst,       // The run ended (time limit or a failure) before either: the last state.
};
std::string_view ToString(ReturnKind kind);

struct ReturnPoint {
  ReturnKind kind = ReturnKind::kEndedFirst;
  double time = 0.0;                                      // t* [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     // P_G(t*) [m], inertial
  Eigen::Vector3d miss_vector = Eigen::Vector3d::Zero();  // P_G(t*) - C [m]
  double miss_distance = 0.0;                             // |miss_vector| [m]
  double ground_speed = 0.0;                              // |V_G(t*)| [m/s]
  // V_G(t*) [m/s], inertial: at a closest approach the miss is perpendicular to it, so an exact
  // return is two conditions, in the plane normal to it (return_family.h).
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double airspeed = 0.0;  // |V_G(t*) - W| [m/s]
};

struct FlightSample {
  double time = 0.0;          // [s]
  StateVector<double> state;  // see state.h for the layout; the quaternion has unit norm.
  double energy = 0.0;        // mechanical energy at this instant [J] (MechanicalEnergy below)
};

// The boomerang's mechanical energy over the flight: 1/2 m |V_G|^2 + 1/2 omega . I omega + m g Z,
// V_G relative to the ground [J]. In still air every aerodynamic force can only take energy away
// (lift is perpendicular to the flow, drag along it, the wake carries some off), so the energy
// never rises above its initial value except by integration error: a model that lets it rise
// creates energy (energy_check.h).
struct MechanicalEnergy {
  double initial = 0.0;   // at release
  double final = 0.0;     // at the end of the flight
  double max = 0.0;       // the largest, at the ends of the integrator's steps
  double max_time = 0.0;  // when it was largest [s]
};

struct FlightResult {
  FlightEndReason end_reason = FlightEndReason::kReachedMaxTime;

  double flight_time = 0.0;            // Time of the last state [s].
  double max_height = 0.0;             // Highest Z of G over the flight [m].
  double max_range = 0.0;              // Largest horizontal distance of G from the thrower [m].
  double outbound_range = 0.0;         // The same, over [0, return time] only [m].
  bool reached_outbound_peak = false;  // Whether the distance to C ever stopped growing.
  ReturnPoint return_point;
  std::optional<Eigen::Vector3d> landing_point;  // Where G touched Z = 0, if it did.
  MechanicalEnergy energy;

  // Samples every output_interval from release, plus the final state (empty if not recorded).
  std::vector<FlightSample> samples;

  long steps = 0;            // Accepted integrator steps.
  long rejected_steps = 0;   // Rejected trial steps (dopri5).
  long rhs_evaluations = 0;  // Right-hand-side evaluations.

  // True when the run ended for a physical reason (landed, time limit, stopped at the return),
  // false when it was cut short by the numerics or the input.
  bool IsPhysical() const;
  // True when the caller's stop condition ended it (kDeadlinePassed, kInterrupted): neither the
  // throw's outcome nor a failure of it, and flying it again later would give one.
  bool WasStopped() const;
  // One sentence on why it ended, for people ("landed after 5.82 s"). Formatted on demand from
  // end_reason and the figures above: the optimizer flies hundreds of thousands of flights, on
  // Jets too, whose words nobody reads.
  std::string Message() const;
};

}  // namespace boomerang

#endif  // BOOMERANG_FLIGHT_FLIGHT_RESULT_H_
