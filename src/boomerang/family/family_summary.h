// What TraceReturnFamily found (in the style of OptimizationSummary): every member of the family
// of exact returns it traced, with its flight and how forgiving it is, the curves they lie on and
// why each ends, the turning and branch points met, what it cost, and reports for people.
#ifndef BOOMERANG_FAMILY_FAMILY_SUMMARY_H_
#define BOOMERANG_FAMILY_FAMILY_SUMMARY_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/dispersion/dispersion.h"
#include "boomerang/flight/flight_result.h"
#include "boomerang/model/problem.h"

namespace boomerang {

enum class FamilyTermination {
  kTraced,       // every curve ended by its own rules (bounds, constraints, the step control, ...)
  kMaxMembers,   // FamilyOptions::max_members was reached
  kNoStart,      // the start is not a return and could not be corrected onto the family
  kTimeLimit,    // max_time_s ended the tracing: the members so far
  kInterrupted,  // FamilyOptions::interrupt was raised (Ctrl-C): the members so far
  kForcedStop,   // the progress callback asked to stop
};
// "traced", "max_members", "no_start", "time_limit", "interrupted", "forced_stop".
std::string_view ToString(FamilyTermination type);

// Why one end of a traced curve is where it is.
enum class FamilyEndKind {
  kBound,        // a free parameter reached a bound of [optimize.bounds]
  kConstraint,   // a constraint of [optimize] (min_range, max_height, ...) would break
  kReturnKind,   // beyond it the flight lands (or the run ends) before it comes back
  kStepControl,  // the step would have to shrink below min_step: the curve ends, turns too
                 // sharply, or the corrector cannot follow it (a singular point)
  kClosedLoop,   // the curve came back to its start: the family is a closed loop
  kMaxMembers,   // max_members
  kStopped,      // time limit, interrupt or forced stop
};
std::string_view ToString(FamilyEndKind kind);

struct FamilyCurveEnd {
  FamilyEndKind kind = FamilyEndKind::kStepControl;
  ThrowParameter parameter = ThrowParameter::kSpeed;  // kBound: which
  bool upper = false;                                 // kBound: the upper bound, else the lower
  std::string constraint;   // kConstraint: its [optimize] key ("min_range", ...)
  std::string description;  // in words
};

// The first-order change of the miss vector with one free parameter, per unit of its file key
// (m, m/s, deg, rev/s): a column of the miss Jacobian, from the central difference of the return
// point over +-a tenth of a unit, flown at the problem's [simulation] settings, in the plane
// normal to the return velocity (family/miss_sensitivities.h).
struct MissSensitivity {
  ThrowParameter parameter = ThrowParameter::kSpeed;
  Eigen::Vector3d miss_per_unit = Eigen::Vector3d::Zero();  // [m per file unit]
  double horizontal_miss_per_unit = 0.0;                    // |its X, Y part|
};

struct MemberForgiveness {
  // One per free parameter, in ThrowParameter order.
  std::vector<MissSensitivity> sensitivities;
  // sqrt(sum of horizontal_miss_per_unit^2): the horizontal miss of independent errors of one
  // file unit in every free parameter, to first order [m]. Smaller is more forgiving. NaN (and
  // the sensitivities' entries too) when the time limit or an interrupt cut its flights short
  // (miss_sensitivities.h): such a member is never the most forgiving by it.
  double linearized_miss = 0.0;
  // Under the DispersionSpec TraceReturnFamily was given, when it has any and dispersion_samples >
  // 0, and at least one of the member's scattered throws was flown before a time limit or an
  // interrupt (unknown otherwise).
  std::optional<ProportionEstimate> catch_probability;
  std::optional<double> rms_miss;  // [m] of the same samples, when one of them could be used
};

struct ReturnFamilyMember {
  int curve = 0;           // index into ReturnFamilySummary::curves
  double arclength = 0.0;  // along its curve from the start's point, in box units (signed)
  ThrowParameters throw_parameters;  // SI units and radians
  // The throw flown whole with the problem's [simulation] settings (no samples): its return
  // point, figures and energy.
  FlightResult flight;
  // The smallest singular value of the return conditions' Jacobian (two rows, one column per
  // traced parameter) [m per box unit]: near 0 where branches meet.
  double smallest_singular_value = 0.0;
  MemberForgiveness forgiveness;
};

// Where a traced parameter reaches an extreme along a curve (the curve turns back in it).
struct FamilyTurningPoint {
  int curve = 0;
  int after_member = 0;  // between members after_member and after_member + 1
  ThrowParameter parameter = ThrowParameter::kSpeed;
  bool maximum = false;
  ThrowParameters throw_parameters;  // interpolated between the two members
};

// Where another branch of returns crosses a curve: the return conditions' Jacobian loses rank
// between two members (det [J; t] changes sign).
struct FamilyBranchPoint {
  int curve = 0;
  int after_member = 0;
  ThrowParameters throw_parameters;      // interpolated
  double smallest_singular_value = 0.0;  // the smaller of the two members'
};

struct FamilyCurve {
  std::vector<ThrowParameter> traced;  // the three parameters that vary along it
  // The other free parameters, held at these values (SI units, radians) along the curve.
  std::vector<std::pair<ThrowParameter, double>> held;
  int first_member = 0;    // its members are members[first_member, first_member + member_count),
  int member_count = 0;    // in order along the curve
  FamilyCurveEnd ends[2];  // [0] at its first member, [1] at its last
};

struct ReturnFamilySummary {
  FamilyTermination termination_type = FamilyTermination::kNoStart;
  std::string message;  // Why it ended, in words.

  Problem problem;            // as given: its [throw] is the start
  DispersionSpec dispersion;  // as given: the scatter the catch probabilities are under
  std::vector<ThrowParameter> free_parameters;
  // Calm air with the catch point above the thrower: every rotation of a return about the
  // vertical is another return, so the azimuth is held (and not meshed) unless fewer than three
  // other parameters are free.
  bool azimuth_is_symmetry = false;
  std::vector<ReturnFamilyMember> members;  // curve by curve, in order along each
  int start_member = -1;                    // the member the start was corrected to (-1: none)
  std::vector<FamilyCurve> curves;
  std::vector<FamilyTurningPoint> turning_points;
  std::vector<FamilyBranchPoint> branch_points;
  std::vector<std::string> notes;  // mesh curves that could not be started, and why

  long flights = 0;  // of the return conditions alone (double)
  // With their Jacobian (ceres::Jet): the tracing's and its starts' (Newton, the local stage),
  // and one per member whose sensitivity flights failed (its miss Jacobian then stands in).
  long jacobian_flights = 0;
  long member_flights = 0;       // the members' own flights and their dispersion samples (double)
  long sensitivity_flights = 0;  // two per member and free parameter (double)
  double wall_time_s = 0.0;
  bool time_limit_reached = false;
  // Threads of num_threads the system would not start for the members' flights (a memory or
  // process limit): they ran on the others, with the same figures.
  int threads_refused = 0;

  bool HasMembers() const { return !members.empty(); }
  std::string BriefReport() const;  // One line.
  std::string FullReport() const;   // The curves, their ends, the turning and branch points.
};

}  // namespace boomerang

#endif  // BOOMERANG_FAMILY_FAMILY_SUMMARY_H_
