// The family of exact returns traced on flights: every member returns and meets the constraints
// when flown again; in calm air the family is the circle of azimuths; traces from different
// starts on one curve, and in either direction, lie on the same curve; the curve ends where its
// rules say; the preferences pick what they promise; time limits, interrupts and the member cap
// end the tracing with the members so far; a member's sensitivities are the central differences
// of its return point that define them, and agree with the Jet Jacobian on a smooth model to
// their truncation error. Bounds come from the corrector's tolerance, the step control's limits,
// the problem's own tolerances and the difference method's order, never from a run.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "boomerang/core/units.h"
#include "boomerang/family/family_choice.h"
#include "boomerang/family/miss_sensitivities.h"
#include "boomerang/family/return_conditions.h"
#include "boomerang/family/return_family.h"
#include "boomerang/flight/simulation.h"
#include "boomerang/model/throw_parameter_units.h"
#include "boomerang/model/throw_state.h"
#include "boomerang/objective/local_polish.h"
#include "boomerang/objective/throw_objective.h"
#include "boomerang/search/optimizer.h"
#include "jacobian_check.h"
#include "simulated_clock.h"
#include "test_problems.h"

namespace boomerang {
namespace {

// The options a command line would use, without a binding time limit.
// (The reader gives [family] the file's optimize.tolerance.)
FamilyOptions OptionsFor(const ProblemFile& file) { return testing::WithoutTimeLimit(file.family); }

// problems/paper_wind.toml with its [throw] near a return: the optimizer's answer
// (docs/optimizer.md, GN_DIRECT_L) to the digits shown, a few centimetres from the family; the
// tracer corrects it onto the family by Newton's method (as the tests below check of every member),
// so that the tests need no search of their own.
ProblemFile WindProblemNearItsAnswer() {
  return testing::LoadShippedProblemFile(
      "paper_wind.toml",
      {"throw.elevation_deg=20.56", "throw.azimuth_deg=-133.37", "throw.layover_deg=75.12"});
}

// The paper's boomerang in calm air, speed and spin fixed at paper_calm.toml's answer, the
// direction free all round: [throw] is that answer rounded (problems/paper_calm_dispersion.toml),
// a few centimetres from a return.
ProblemFile CalmCircleProblem() {
  ProblemFile f = testing::LoadShippedProblemFile(
      "paper_calm.toml",
      {"throw.speed=13.93", "throw.elevation_deg=14.07", "throw.azimuth_deg=14.91",
       "throw.layover_deg=88.38", "optimize.bounds.azimuth_deg=[-180, 180]"});
  f.problem.optimization.bounds[static_cast<int>(ThrowParameter::kSpeed)].reset();
  f.problem.optimization.bounds[static_cast<int>(ThrowParameter::kSpinRate)].reset();
  return f;
}

double Value(const ThrowParameters& t, ThrowParameter p) {
  return ToThrowVector(t)[static_cast<int>(p)];
}

// B B^T for the miss plane's basis B at a return velocity: the projection the sensitivities use.
Eigen::Matrix3d OntoMissPlane(const Eigen::Vector3d& return_velocity) {
  const Eigen::Matrix<double, 3, 2> b = internal::MissPlaneBasis(return_velocity);
  return b * b.transpose();
}

// p's return point with q moved by +-step [SI] and the catch point held where p's own throw puts
// it, as ComputeMissSensitivities means to fly them, but moved here by hand on the throw vector:
// the shift P(+) - P(-).
Eigen::Vector3d CentralShift(const Problem& p, ThrowParameter q, double step) {
  const auto moved = [&](double delta) {
    Problem m = p;
    m.objective.catch_point = p.CatchPoint();
    ThrowVector<double> t = ToThrowVector(p.throw_parameters);
    t[static_cast<int>(q)] += delta;
    SetFromThrowVector(t, &m.throw_parameters);
    return Simulate(m).return_point.position;
  };
  return moved(step) - moved(-step);
}

// The central difference per file unit of q, onto the miss plane, in the library's order.
Eigen::Vector3d MissPerUnit(const Eigen::Matrix3d& onto_miss_plane, const Eigen::Vector3d& shift,
                            ThrowParameter q, double step) {
  return onto_miss_plane * (shift / (2.0 * step)) * FileUnitOf(q).si_per_unit;
}

// A member's point in box units of the problem's free parameters.
Eigen::VectorXd BoxPoint(const Problem& p, const ThrowParameters& t) {
  std::vector<double> u;
  for (int i = 0; i < kThrowParameterCount; ++i) {
    if (const auto& b = p.optimization.bounds[i]) {
      u.push_back((ToThrowVector(t)[i] - b->lower) / (b->upper - b->lower));
    }
  }
  return Eigen::Map<Eigen::VectorXd>(u.data(), static_cast<int>(u.size()));
}

double DistanceToPolyline(const Eigen::VectorXd& x, const std::vector<Eigen::VectorXd>& line) {
  double best = (x - line.front()).norm();
  for (size_t k = 0; k + 1 < line.size(); ++k) {
    const Eigen::VectorXd d = line[k + 1] - line[k];
    const double u = std::clamp((x - line[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (x - line[k] - u * d).norm());
  }
  return best;
}

std::vector<Eigen::VectorXd> Polyline(const ReturnFamilySummary& f) {
  std::vector<Eigen::VectorXd> line;
  for (const ReturnFamilyMember& m : f.members)
    line.push_back(BoxPoint(f.problem, m.throw_parameters));
  return line;
}

// How far a member may lie from another trace's polyline of the same curve, in box units: the
// arc between two members strays from their chord by at most chord tan(max_turn / 4) (twice the
// constant-curvature sagitta, for curvature that varies over a step; the chord is at most
// max_step sqrt(5) / 2, the corrector landing within half a step of the prediction), plus each
// member's own distance from the curve, |F| / sigma_min to first order (doubled for the second
// order), |F| being its miss.
double CurveDistanceBound(const FamilyOptions& o, const ReturnFamilyMember& m) {
  const double chord = o.max_step * std::sqrt(5.0) / 2;
  const double corrector = FamilyOptions::kCorrectorShareOfReturnTolerance * o.return_tolerance_m;
  return chord * std::tan(o.max_turn / 4) + 2 * 2 * corrector / m.smallest_singular_value;
}

void ExpectOnTheSameCurve(const ReturnFamilySummary& a, const ReturnFamilySummary& b,
                          const FamilyOptions& o) {
  const std::vector<Eigen::VectorXd> line = Polyline(a);
  for (const ReturnFamilyMember& m : b.members) {
    EXPECT_LE(DistanceToPolyline(BoxPoint(b.problem, m.throw_parameters), line),
              CurveDistanceBound(o, m))
        << "azimuth " << RadiansToDegrees(m.throw_parameters.azimuth);
  }
}

TEST(FamilyOptions, DefaultsAreValidAndBadValuesAreNamed) {
  std::string error;
  EXPECT_TRUE(FamilyOptions().IsValid(&error)) << error;
  FamilyOptions o;
  o.min_step = 1.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("min_step"), std::string::npos) << error;
  o = FamilyOptions();
  o.max_members = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_members"), std::string::npos) << error;
  for (std::string_view name : FamilyPreferenceNames()) {
    FamilyPreference p = FamilyPreference::kFirstFound;
    EXPECT_TRUE(StringToFamilyPreference(name, &p));
    EXPECT_EQ(ToString(p), name);
  }
  FamilyPreference unchanged = FamilyPreference::kGentlestCatch;
  EXPECT_FALSE(StringToFamilyPreference("best", &unchanged));
  EXPECT_EQ(unchanged, FamilyPreference::kGentlestCatch);
}

TEST(ReturnFamily, MisuseThrowsWithTheDocumentedPrecondition) {
  ProblemFile file = testing::LoadShippedProblemFile("paper_wind.toml");
  Problem& p = file.problem;
  FamilyOptions o = OptionsFor(file);
  o.max_step = 0.0;
  EXPECT_THROW(TraceReturnFamily(p, o), std::invalid_argument);
  p.optimization.bounds = {};
  std::string error;
  EXPECT_FALSE(IsValidForFamily(p, file.dispersion, &error));
  EXPECT_THROW(TraceReturnFamily(p, OptionsFor(file)), std::invalid_argument);
}

TEST(ReturnFamily, TheTracedParametersPreferTheThrowersOnesAndCalmAirHoldsTheAzimuth) {
  const Problem wind = testing::LoadShippedProblem("paper_wind.toml");
  EXPECT_FALSE(AzimuthIsSymmetry(wind));
  EXPECT_EQ(TracedParameters(wind),
            (std::vector<ThrowParameter>{ThrowParameter::kElevation, ThrowParameter::kAzimuth,
                                         ThrowParameter::kLayover}));
  const Problem calm = testing::LoadShippedProblem("paper_calm.toml");
  EXPECT_TRUE(AzimuthIsSymmetry(calm));
  EXPECT_EQ(TracedParameters(calm),
            (std::vector<ThrowParameter>{ThrowParameter::kSpeed, ThrowParameter::kElevation,
                                         ThrowParameter::kLayover}));
  // A catch point off the thrower's vertical breaks the symmetry.
  Problem off = calm;
  off.objective.catch_point = Eigen::Vector3d(1.0, 0.0, 1.5);
  EXPECT_FALSE(AzimuthIsSymmetry(off));
}

// The basis of the plane normal to V: orthonormal, normal to V, its first vector horizontal.
TEST(ReturnConditions, TheMissPlaneBasisIsOrthonormalAndNormalToTheVelocity) {
  const Eigen::Vector3d v(-12.0, 5.0, -3.0);
  const Eigen::Matrix<double, 3, 2> b = internal::MissPlaneBasis(v);
  // Z x V is exact (products with 0 and 1); each column is then normalised (|e|^2 = 1 to ~3 eps)
  // and the second is normal to the first to its cross product's rounding: a few eps over the
  // four entries of B^T B - I. B^T V is a few eps of |V| = 13.3 m/s: ~5e-15, within 1e-13.
  EXPECT_NEAR((b.transpose() * b - Eigen::Matrix2d::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b.transpose() * v).norm(), 0.0, 1e-13);
  EXPECT_EQ(b(2, 0), 0.0);
  EXPECT_GT(b(2, 1), 0.0);  // e2 = V x e1 points up for a horizontal V
}

// At a closest approach (P - C) . V = 0, so the two conditions carry the whole miss; at an exact
// return their Jacobian is the derivative of F itself (the basis's own change multiplies a zero
// miss), which central differences confirm with jacobian_check.h's bound.
TEST(ReturnConditions, TheTwoConditionsAreTheMissAndTheirJacobianIsExactOnTheFamily) {
  ProblemFile p_file = WindProblemNearItsAnswer();
  Problem& p = p_file.problem;
  p.simulation.integrator_tolerance = 1e-12;
  const internal::ReturnConditions conditions(p, 0.0, {});
  const ThrowObjective& objective = conditions.objective();
  // The answer at the looser tolerance of the file, corrected onto the family at this one.
  internal::ContinuationOptions tight;
  tight.tolerance = 1e-10;
  internal::CurvePoint point;
  long evaluations = 0;
  ASSERT_TRUE(internal::CorrectOntoCurve(
      conditions,
      conditions.BoxCoordinates(objective.FreeValues(ToThrowVector(p.throw_parameters))), tight,
      &point, &evaluations));
  const Eigen::VectorXd u = point.x;
  const internal::CurveEvaluation e = conditions.Evaluate(u, true);
  ASSERT_TRUE(e.ok);
  EXPECT_LE(e.f.norm(), tight.tolerance);
  // Away from the family too: a throw 1 deg off still comes to a closest approach.
  Eigen::VectorXd off = u;
  off(0) += DegreesToRadians(1.0) / conditions.Width(0);
  const internal::CurveEvaluation e_off = conditions.Evaluate(off, false);
  const ObjectiveEvaluation judged = objective.Evaluate(conditions.FreeValues(off).data());
  ASSERT_EQ(judged.return_kind, ReturnKind::kClosestApproach);
  EXPECT_NEAR(e_off.f.norm(), judged.miss_distance, 1e-12 * (1 + judged.miss_distance));
  const double h = 1e-4;  // in SI units, as jacobian_check.h
  for (int k = 0; k < conditions.dimension(); ++k) {
    Eigen::VectorXd plus = u, minus = u;
    plus(k) += h / conditions.Width(k);
    minus(k) -= h / conditions.Width(k);
    const Eigen::VectorXd numeric =
        (conditions.Evaluate(plus, false).f - conditions.Evaluate(minus, false).f) / (2 * h);
    // jacobian_check.h's bound at tolerance 1e-12 (set above): noise 2e-10 / h and truncation
    // h^2 |F'''| / 6 below 1e-5 for h = 1e-4, hence 1e-5 (1 + |J|).
    for (int i = 0; i < 2; ++i) {
      const double exact = e.jacobian(i, k) / conditions.Width(k);
      EXPECT_NEAR(exact, numeric(i), 1e-5 * (1.0 + std::abs(numeric(i)))) << i << " " << k;
    }
  }
}

// The first test: every member, flown again with the file's own settings, returns within
// optimize.tolerance at a closest approach, inside the bounds, and meets every constraint as the
// optimizer judges them.
TEST(ReturnFamily, EveryMemberReturnsWithinTheToleranceAndMeetsTheConstraints) {
  const ProblemFile p_file = WindProblemNearItsAnswer();
  const Problem& p = p_file.problem;
  const FamilyOptions o = OptionsFor(p_file);
  const ReturnFamilySummary f = TraceReturnFamily(p, o);
  ASSERT_EQ(f.termination_type, FamilyTermination::kTraced) << f.FullReport();
  ASSERT_GE(f.members.size(), 3u);
  ASSERT_EQ(f.curves.size(), 1u);
  ThrowObjective judge(p, p.simulation);
  for (const ReturnFamilyMember& m : f.members) {
    Problem again = p;
    again.throw_parameters = m.throw_parameters;
    const FlightResult flight = Simulate(again);
    EXPECT_EQ(flight.return_point.kind, ReturnKind::kClosestApproach);
    EXPECT_LE(flight.return_point.miss_distance, p_file.optimizer.return_tolerance_m);
    // The corrector's own target, a tenth of it.
    EXPECT_LE(flight.return_point.miss_distance, FamilyOptions::kCorrectorShareOfReturnTolerance *
                                                     p_file.optimizer.return_tolerance_m);
    EXPECT_EQ(flight.return_point.miss_distance, m.flight.return_point.miss_distance);
    const ObjectiveEvaluation e =
        judge.Evaluate(judge.FreeValues(ToThrowVector(m.throw_parameters)).data());
    EXPECT_EQ(DescribeConstraintViolations(p.optimization, e,
                                           kConstraintSlack * p_file.optimizer.return_tolerance_m),
              "");
    for (int i = 0; i < kThrowParameterCount; ++i) {
      if (const auto& b = p.optimization.bounds[i]) {
        EXPECT_GE(ToThrowVector(m.throw_parameters)[i], b->lower);
        EXPECT_LE(ToThrowVector(m.throw_parameters)[i], b->upper);
      }
    }
    EXPECT_EQ(m.forgiveness.sensitivities.size(), 3u);
    EXPECT_FALSE(m.forgiveness.catch_probability.has_value());  // no scatter in the file
  }
  // The start is a member, and the members run in order along the curve.
  ASSERT_GE(f.start_member, 0);
  EXPECT_EQ(f.members[f.start_member].arclength, 0.0);
  for (size_t k = 1; k < f.members.size(); ++k) {
    EXPECT_GT(f.members[k].arclength, f.members[k - 1].arclength);
  }
  // An end on a bound is on it, to the located margin (1e-6 of the bound's width).
  const FamilyCurve& c = f.curves.front();
  for (int e = 0; e < 2; ++e) {
    const ReturnFamilyMember& end = f.members[e == 0 ? 0 : f.members.size() - 1];
    if (c.ends[e].kind != FamilyEndKind::kBound) continue;
    const ParameterBounds& b = *p.optimization.bounds[static_cast<int>(c.ends[e].parameter)];
    const double at = c.ends[e].upper ? b.upper : b.lower;
    // A bound's margin is the box coordinate u itself (return_conditions.cc), and the crossing is
    // kept once it is within margin_tolerance = 1e-6 (curve_continuation.h), which regula falsi
    // on a margin smooth in the step reaches within its 12 iterations: 1e-6 of the width, plus
    // the rounding of lower + u width; 2e-6 keeps a factor two.
    EXPECT_NEAR(Value(end.throw_parameters, c.ends[e].parameter), at, 2e-6 * (b.upper - b.lower));
  }
}

// In calm air a throw turned about the vertical is the same throw: the family is the circle of
// azimuths, from one azimuth bound to the other, with the layover and the elevation constant.
// Each member is within |F| / sigma_min (box units) of the exact circle, doubled for the second
// order; so its layover and elevation are within that of the start's (itself on the circle
// within its own bound).
TEST(ReturnFamily, InCalmAirTheFamilyIsTheCircleOfAzimuths) {
  const ProblemFile file = CalmCircleProblem();
  const Problem& p = file.problem;
  const FamilyOptions o = OptionsFor(file);
  const ReturnFamilySummary f = TraceReturnFamily(p, o);
  ASSERT_EQ(f.termination_type, FamilyTermination::kTraced) << f.FullReport();
  ASSERT_EQ(f.curves.size(), 1u);
  const FamilyCurve& c = f.curves.front();
  for (const FamilyCurveEnd& end : c.ends) {
    EXPECT_EQ(end.kind, FamilyEndKind::kBound) << end.description;
    EXPECT_EQ(end.parameter, ThrowParameter::kAzimuth);
  }
  EXPECT_NE(c.ends[0].upper, c.ends[1].upper);
  const ReturnFamilyMember& start = f.members[f.start_member];
  const auto off_circle = [](const ReturnFamilyMember& m) {
    return 2 * m.flight.return_point.miss_distance / m.smallest_singular_value;
  };
  for (const ReturnFamilyMember& m : f.members) {
    const double bound = off_circle(m) + off_circle(start);
    for (const ThrowParameter q : {ThrowParameter::kLayover, ThrowParameter::kElevation}) {
      const ParameterBounds& b = *p.optimization.bounds[static_cast<int>(q)];
      EXPECT_LE(std::abs(Value(m.throw_parameters, q) - Value(start.throw_parameters, q)),
                bound * (b.upper - b.lower))
          << ThrowParameterKey(q) << " at azimuth " << RadiansToDegrees(m.throw_parameters.azimuth);
    }
  }
  // The whole circle: no turning point in the azimuth.
  for (const FamilyTurningPoint& t : f.turning_points) {
    EXPECT_NE(t.parameter, ThrowParameter::kAzimuth);
  }
}

// Traced again from another member of the curve, and from its last member (one direction leaves
// the box at once, the other runs the whole curve backwards): every member of each lies on the
// first trace's curve within CurveDistanceBound, and the ends are the same.
TEST(ReturnFamily, TracesFromDifferentReturnsAndInEitherDirectionAgree) {
  const ProblemFile file = WindProblemNearItsAnswer();
  const Problem& p = file.problem;
  const FamilyOptions o = OptionsFor(file);
  const ReturnFamilySummary a = TraceReturnFamily(p, o);
  ASSERT_EQ(a.termination_type, FamilyTermination::kTraced) << a.FullReport();
  ASSERT_GE(a.members.size(), 4u);
  const int n = static_cast<int>(a.members.size());
  for (const int from : {n / 4, n - 1}) {
    SCOPED_TRACE(from);
    Problem q = p;
    q.throw_parameters = a.members[from].throw_parameters;
    const ReturnFamilySummary b = TraceReturnFamily(q, o);
    ASSERT_EQ(b.termination_type, FamilyTermination::kTraced) << b.FullReport();
    ExpectOnTheSameCurve(a, b, o);
    ExpectOnTheSameCurve(b, a, o);
    for (int e = 0; e < 2; ++e) {
      EXPECT_EQ(a.curves[0].ends[e].kind, b.curves[0].ends[e].kind);
      EXPECT_EQ(a.curves[0].ends[e].parameter, b.curves[0].ends[e].parameter);
    }
    EXPECT_EQ(a.turning_points.size(), b.turning_points.size());
  }
}

// A curve that ends on a constraint: paper_calm.toml with the spin held at its answer's (10 rev/s);
// the end member is on min_range, to the constraint slack and the located margin.
TEST(ReturnFamily, ACurveEndsWhereAConstraintWouldBreak) {
  // Near its answer (README), corrected onto the family by the tracer.
  ProblemFile file = testing::LoadShippedProblemFile(
      "paper_calm.toml", {"throw.speed=13.93", "throw.elevation_deg=14.07",
                          "throw.azimuth_deg=-14.99", "throw.layover_deg=88.38"});
  Problem& p = file.problem;
  p.optimization.bounds[static_cast<int>(ThrowParameter::kSpinRate)].reset();
  const FamilyOptions o = OptionsFor(file);
  const ReturnFamilySummary f = TraceReturnFamily(p, o);
  ASSERT_EQ(f.termination_type, FamilyTermination::kTraced) << f.FullReport();
  ASSERT_EQ(f.curves.size(), 1u);  // the symmetric azimuth is held, not meshed
  bool found = false;
  for (int e = 0; e < 2; ++e) {
    if (f.curves[0].ends[e].kind != FamilyEndKind::kConstraint) continue;
    found = true;
    EXPECT_EQ(f.curves[0].ends[e].constraint, "min_range");
    const ReturnFamilyMember& end = f.members[e == 0 ? 0 : f.members.size() - 1];
    const double slack = kConstraintSlack * o.return_tolerance_m;
    EXPECT_GE(end.flight.outbound_range, p.optimization.min_range - slack);
    EXPECT_LE(end.flight.outbound_range, p.optimization.min_range - slack + 1e-6);
  }
  EXPECT_TRUE(found) << f.FullReport();
  // Every member has its sensitivities, the end located on the constraint included: a return
  // moves when its throw does, so none is infinitely forgiving.
  for (const ReturnFamilyMember& m : f.members) {
    EXPECT_TRUE(std::isfinite(m.forgiveness.linearized_miss));
    EXPECT_GT(m.forgiveness.linearized_miss, 0.0);
  }
}

// Two free parameters: two conditions, so the returns are isolated: the family is the start.
TEST(ReturnFamily, WithTwoFreeParametersTheReturnIsIsolated) {
  ProblemFile file = WindProblemNearItsAnswer();
  Problem& p = file.problem;
  p.optimization.bounds[static_cast<int>(ThrowParameter::kAzimuth)].reset();
  const ReturnFamilySummary f = TraceReturnFamily(p, OptionsFor(file));
  ASSERT_EQ(f.members.size(), 1u) << f.FullReport();
  EXPECT_EQ(f.termination_type, FamilyTermination::kTraced);
  EXPECT_LE(f.members[0].flight.return_point.miss_distance, file.optimizer.return_tolerance_m);
}

TEST(ReturnFamily, AStartThatCannotReturnIsAnAnswerWithAReason) {
  const ProblemFile file = testing::LoadShippedProblemFile("vacuum_no_return.toml");
  const Problem& p = file.problem;
  const ReturnFamilySummary f = TraceReturnFamily(p, OptionsFor(file));
  EXPECT_EQ(f.termination_type, FamilyTermination::kNoStart);
  EXPECT_TRUE(f.members.empty());
  EXPECT_FALSE(f.HasMembers());
  EXPECT_NE(f.message.find("optimize first"), std::string::npos) << f.message;
}

// The members so far, each a return, when Ctrl-C, the time limit (on a simulated clock that
// moves only when the test says) or the callback stops the tracing; max_members caps it.
TEST(ReturnFamily, StopsWithTheMembersSoFar) {
  const ProblemFile p_file = WindProblemNearItsAnswer();
  const Problem& p = p_file.problem;
  const auto check_members = [&](const ReturnFamilySummary& f) {
    ASSERT_FALSE(f.members.empty()) << f.FullReport();
    for (const ReturnFamilyMember& m : f.members) {
      EXPECT_LE(m.flight.return_point.miss_distance, p_file.optimizer.return_tolerance_m);
    }
  };
  {
    std::atomic<bool> interrupt{false};
    FamilyOptions o = OptionsFor(p_file);
    o.interrupt = &interrupt;
    o.progress = [&](const FamilyProgress& progress) {
      if (progress.stage == FamilyStage::kTrace && progress.members >= 3) interrupt = true;
      return true;
    };
    const ReturnFamilySummary f = TraceReturnFamily(p, o);
    EXPECT_EQ(f.termination_type, FamilyTermination::kInterrupted) << f.message;
    check_members(f);
  }
  {
    testing::SimulatedClock clock;
    FamilyOptions o = OptionsFor(p_file);
    o.clock = &clock;
    o.max_time_s = 100.0;
    o.progress = [&](const FamilyProgress& progress) {
      // Past the tracing's 90 s, before the members' flights' 100 s.
      if (progress.stage == FamilyStage::kTrace && progress.members == 3) clock.Advance(95.0);
      return true;
    };
    const ReturnFamilySummary f = TraceReturnFamily(p, o);
    EXPECT_EQ(f.termination_type, FamilyTermination::kTimeLimit) << f.message;
    EXPECT_TRUE(f.time_limit_reached);
    check_members(f);
  }
  {
    FamilyOptions o = OptionsFor(p_file);
    o.progress = [](const FamilyProgress& progress) { return progress.members < 2; };
    const ReturnFamilySummary f = TraceReturnFamily(p, o);
    EXPECT_EQ(f.termination_type, FamilyTermination::kForcedStop) << f.message;
    check_members(f);
  }
  {
    FamilyOptions o = OptionsFor(p_file);
    o.max_members = 5;
    const ReturnFamilySummary f = TraceReturnFamily(p, o);
    EXPECT_EQ(f.termination_type, FamilyTermination::kMaxMembers) << f.message;
    EXPECT_LE(f.members.size(), 5u);
    check_members(f);
  }
}

// With scatter in the file every member gets a catch probability over min(samples, the cap)
// throws, the same draws for each (six members: what holds of each holds of any number).
TEST(ReturnFamily, WithScatterEveryMemberHasACatchProbability) {
  ProblemFile p_file = WindProblemNearItsAnswer();
  Problem& p = p_file.problem;
  p_file.dispersion.speed_sd = 0.5;
  p_file.dispersion.azimuth_sd = DegreesToRadians(2.0);
  p_file.dispersion.samples = 1000;
  FamilyOptions o = OptionsFor(p_file);
  o.dispersion_samples = 40;
  o.max_members = 6;
  const ReturnFamilySummary f = TraceReturnFamily(p, o, p_file.dispersion);
  ASSERT_TRUE(f.HasMembers()) << f.FullReport();
  for (const ReturnFamilyMember& m : f.members) {
    ASSERT_TRUE(m.forgiveness.catch_probability.has_value());
    EXPECT_EQ(m.forgiveness.catch_probability->trials, 40);
    EXPECT_GT(m.forgiveness.linearized_miss, 0.0);
  }
  const int best = PreferredMember(f, FamilyPreference::kMostForgiving);
  for (const ReturnFamilyMember& m : f.members) {
    EXPECT_LE(m.forgiveness.catch_probability->estimate,
              f.members[best].forgiveness.catch_probability->estimate);
  }
}

// The definition: a member's sensitivity to a parameter is the central difference of its return
// point over +-a tenth of the parameter's file unit, each throw flown whole with the problem's own
// settings, per file unit, in the plane normal to its return velocity. Flown here by hand with
// Simulate: the same flights (stopping at the return point changes no step before it), so they
// agree to the rounding of the arithmetic.
TEST(ReturnFamily, AMembersSensitivitiesAreCentralDifferencesOfItsReturnPoint) {
  const ProblemFile file = WindProblemNearItsAnswer();
  const Problem& p = file.problem;
  FamilyOptions o = OptionsFor(file);
  o.max_members = 1;
  const ReturnFamilySummary f = TraceReturnFamily(p, o);
  ASSERT_EQ(f.members.size(), 1u);
  const ReturnFamilyMember& m = f.members[0];
  ASSERT_EQ(m.forgiveness.sensitivities.size(), f.free_parameters.size());
  EXPECT_EQ(f.sensitivity_flights, 2 * static_cast<long>(f.free_parameters.size()));
  Problem member = p;
  member.throw_parameters = m.throw_parameters;
  const Eigen::Matrix3d onto_miss_plane = OntoMissPlane(m.flight.return_point.velocity);
  double sum = 0.0;
  for (size_t c = 0; c < f.free_parameters.size(); ++c) {
    const MissSensitivity& s = m.forgiveness.sensitivities[c];
    EXPECT_EQ(s.parameter, f.free_parameters[c]);
    const double h = 0.1 * FileUnitOf(s.parameter).si_per_unit;
    const Eigen::Vector3d expected =
        MissPerUnit(onto_miss_plane, CentralShift(member, s.parameter, h), s.parameter, h);
    // The same flights (a flight stopped at its return point has the whole flight's return
    // point, return_point_shift_test.cc) and the same operations after them, in the same order:
    // the same bits.
    EXPECT_EQ(s.miss_per_unit, expected) << ThrowParameterKey(s.parameter);
    EXPECT_DOUBLE_EQ(s.horizontal_miss_per_unit, s.miss_per_unit.head<2>().norm());
    sum += s.horizontal_miss_per_unit * s.horizontal_miss_per_unit;
  }
  EXPECT_DOUBLE_EQ(m.forgiveness.linearized_miss, std::sqrt(sum));
}

// On the paper model (constant coefficients: the flight is a smooth function of the throw) at a
// tolerance of 1e-12, where the flights' noise and the steps' dependence on the throw are not
// felt, a central difference over +-h differs from the derivative by its truncation error,
// c h^2 + d h^4 + .... Halving the step takes three quarters of the leading term off, so that
// term is 4/3 |D(h) - D(h/2)| (Richardson), and D(h) - D(h/2) itself falls by four when the step
// halves again (checked below). With the h^4 term at most a quarter of the h^2 term (the window
// of that check), the true error is at most 20/11 of the estimate: the terms are vectors, c and
// d not parallel, so |c + e| / |c + 5e/4| for any |e| <= |c| / 4 (e = d h^2), at most
// (1 + 1/4) / (1 - 5/16); for parallel ones it would be 12/11. Beside it, the Jet Jacobian's own
// error: testing::CheckedJacobian holds it within 1e-5 (1 + |J|) per entry of central differences
// of 1e-4 whose error is below the same, so within 2e-5 (sqrt(3) + |J|) per column of three; and
// the flights' noise, their global error below 1e-10 m at 1e-12 (jacobian_check.h) over the
// difference's 2h.
TEST(MissSensitivities, AgreeWithTheJetJacobianToTheirTruncationErrorOnASmoothModel) {
  ProblemFile file = WindProblemNearItsAnswer();
  Problem& p = file.problem;
  p.simulation.integrator_tolerance = 1e-12;
  const FlightResult flight = Simulate(p);
  const internal::MissSensitivities s =
      internal::ComputeMissSensitivities(p, flight.return_point.velocity, {}, 2);
  EXPECT_EQ(s.jacobian_flights, 0);
  ThrowObjective objective(p, p.simulation);
  const std::vector<double> jacobian =
      testing::CheckedJacobian(objective, objective.FreeValues(ToThrowVector(p.throw_parameters)));
  const int n = objective.num_free();
  ASSERT_EQ(static_cast<int>(s.sensitivities.size()), n);
  const Eigen::Matrix3d onto_miss_plane = OntoMissPlane(flight.return_point.velocity);
  for (int c = 0; c < n; ++c) {
    const ThrowParameter q = s.sensitivities[c].parameter;
    const double unit = FileUnitOf(q).si_per_unit;
    const double h = internal::SensitivityStep(q);
    EXPECT_EQ(h, 0.1 * unit);
    const auto difference = [&](double step) -> Eigen::Vector3d {
      return MissPerUnit(onto_miss_plane, CentralShift(p, q, step), q, step);
    };
    const Eigen::Vector3d half = difference(h / 2), quarter = difference(h / 4);
    const Eigen::Vector3d jet_si(jacobian[c], jacobian[n + c], jacobian[2 * n + c]);
    const Eigen::Vector3d jet = onto_miss_plane * jet_si * unit;
    const Eigen::Vector3d& full = s.sensitivities[c].miss_per_unit;
    const double truncation = 4.0 / 3.0 * (full - half).norm();
    const double jet_error = 2e-5 * (std::sqrt(3.0) + jet_si.norm()) * unit;
    const double noise = 2 * 1e-10 / (2 * h) * unit;
    EXPECT_LE((full - jet).norm(), 20.0 / 11.0 * truncation + jet_error + noise)
        << ThrowParameterKey(q) << ": " << full.transpose() << " against " << jet.transpose();
    // Second order: with D(h) = D + c h^2 + d h^4, (D(h) - D(h/2)) / (D(h/2) - D(h/4)) =
    // 4 (1 + 5e/4) / (1 + 5e/16), e = d h^2 / c. In the asymptotic range that the bound above
    // takes for granted (the h^4 term at most a quarter of the h^2 term, |e| <= 1/4) that is
    // between 4 (11/16) / (59/64) = 2.98 and 4 (21/16) / (69/64) = 4.87.
    const double ratio = (full - half).norm() / (half - quarter).norm();
    EXPECT_GE(ratio, 4.0 * (11.0 / 16.0) / (59.0 / 64.0)) << ThrowParameterKey(q);
    EXPECT_LE(ratio, 4.0 * (21.0 / 16.0) / (69.0 / 64.0)) << ThrowParameterKey(q);
  }
}

// A flight of the central difference that fails (here the throw moved below the ground) has no
// return point: its column is the Jet Jacobian's, one Jacobian flight for the member.
TEST(MissSensitivities, AColumnWhoseFlightFailsIsTheJetJacobians) {
  Problem p = testing::PaperStandardProblem();
  p.throw_parameters.release_height = 0.05;  // 0.1 m lower is below the ground
  p.optimization.bounds[static_cast<int>(ThrowParameter::kReleaseHeight)] = ParameterBounds{0, 3};
  p.optimization.bounds[static_cast<int>(ThrowParameter::kSpeed)] = ParameterBounds{10, 30};
  ASSERT_EQ(Simulate(internal::MovedThrow(p, ThrowParameter::kReleaseHeight, -0.1)).end_reason,
            FlightEndReason::kReleasedBelowGround);
  const FlightResult flight = Simulate(p);
  const internal::MissSensitivities s =
      internal::ComputeMissSensitivities(p, flight.return_point.velocity, {}, 1);
  EXPECT_EQ(s.jacobian_flights, 1);
  EXPECT_EQ(s.flights, 4);
  ASSERT_EQ(s.sensitivities.size(), 2u);
  Problem pinned = p;
  pinned.objective.catch_point = p.CatchPoint();
  ThrowObjective objective(pinned, pinned.simulation);
  std::vector<double> residuals, jacobian;
  internal::EvaluateResidualJacobian(
      objective, objective.FreeValues(ToThrowVector(p.throw_parameters)), &residuals, &jacobian);
  // The release height comes first in ThrowParameter order; its file unit is the metre. The same
  // Jet flight and the same projection: the same bits.
  EXPECT_EQ(s.sensitivities[0].parameter, ThrowParameter::kReleaseHeight);
  const Eigen::Vector3d jet = OntoMissPlane(flight.return_point.velocity) *
                              Eigen::Vector3d(jacobian[0], jacobian[2], jacobian[4]) * 1.0;
  EXPECT_EQ(s.sensitivities[0].miss_per_unit, jet);
  EXPECT_TRUE(s.sensitivities[1].miss_per_unit.allFinite());
}

// Flights cut short by the time limit say nothing about the throw: the member's forgiveness is
// then unknown (NaN), not the zero that the failure penalty's flat derivative would give, and
// most_forgiving never prefers such a member to one whose forgiveness is known.
TEST(MissSensitivities, FlightsCutShortByTheTimeLimitLeaveTheForgivenessUnknown) {
  const ProblemFile file = WindProblemNearItsAnswer();
  const Problem& p = file.problem;
  const FlightResult flight = Simulate(p);
  testing::SimulatedClock clock;
  StopCondition passed;
  passed.clock = &clock;
  passed.deadline_s = clock.Peek() - 1.0;
  const internal::MissSensitivities s =
      internal::ComputeMissSensitivities(p, flight.return_point.velocity, passed, 1);
  EXPECT_FALSE(s.known);
  EXPECT_TRUE(std::isnan(s.linearized_miss));
  ASSERT_EQ(s.sensitivities.size(), 3u);
  for (const MissSensitivity& m : s.sensitivities) EXPECT_TRUE(m.miss_per_unit.hasNaN());

  ReturnFamilySummary f;
  f.problem = p;
  f.members.resize(3);
  f.members[0].forgiveness.linearized_miss = s.linearized_miss;
  f.members[1].forgiveness.linearized_miss = 2.0;
  f.members[2].forgiveness.linearized_miss = 1.5;
  EXPECT_EQ(PreferredMember(f, FamilyPreference::kMostForgiving), 2);
  std::swap(f.members[0], f.members[2]);
  EXPECT_EQ(PreferredMember(f, FamilyPreference::kMostForgiving), 0);
}

// Each member's flights write only its own results: the sensitivities are the same bits on one
// thread and on two, whether the members share the threads (three) or one member's parameters do.
TEST(ReturnFamily, TheSensitivitiesDoNotDependOnTheNumberOfThreads) {
  const ProblemFile file = WindProblemNearItsAnswer();
  for (const int members : {1, 3}) {
    SCOPED_TRACE(members);
    FamilyOptions o = OptionsFor(file);
    o.max_members = members;
    o.num_threads = 1;
    const ReturnFamilySummary one = TraceReturnFamily(file.problem, o);
    o.num_threads = 2;
    const ReturnFamilySummary two = TraceReturnFamily(file.problem, o);
    ASSERT_EQ(one.members.size(), two.members.size());
    ASSERT_FALSE(one.members.empty());
    for (size_t k = 0; k < one.members.size(); ++k) {
      const MemberForgiveness& a = one.members[k].forgiveness;
      const MemberForgiveness& b = two.members[k].forgiveness;
      ASSERT_EQ(a.sensitivities.size(), b.sensitivities.size());
      for (size_t c = 0; c < a.sensitivities.size(); ++c) {
        EXPECT_EQ(a.sensitivities[c].miss_per_unit, b.sensitivities[c].miss_per_unit) << k;
      }
      EXPECT_EQ(a.linearized_miss, b.linearized_miss) << k;
    }
  }
}

TEST(FamilyChoice, TheThrowersRulesAndTheSideOfTheWind) {
  Problem p = testing::LoadShippedProblem("paper_wind.toml");  // wind from azimuth 0
  EXPECT_DOUBLE_EQ(DegreesToTheThrowersSideOfTheWind(p, DegreesToRadians(-45.0)), 45.0);
  EXPECT_DOUBLE_EQ(DegreesToTheThrowersSideOfTheWind(p, DegreesToRadians(170.0)), -170.0);
  ThrowParameters rules;
  rules.layover = DegreesToRadians(ThrowersRules::kLayoverDeg);
  rules.elevation = DegreesToRadians(ThrowersRules::kElevationDeg);
  rules.spin_rate = RevPerSecondToRadPerSecond(ThrowersRules::kSpinRevPerS);
  rules.azimuth = DegreesToRadians(-ThrowersRules::kDirectionDeg);
  // Exact in exact arithmetic: each term's degrees-radians round trip leaves a few ulp of its
  // value (10 to 45), ~1e-15 over its scale, so the root of the sum is 0 or 1 to ~1e-15, which
  // 1e-12 bounds.
  EXPECT_NEAR(TypicalThrowDistance(p, rules), 0.0, 1e-12);
  ThrowParameters off = rules;
  off.layover += DegreesToRadians(ThrowersRules::kLayoverScaleDeg);
  EXPECT_NEAR(TypicalThrowDistance(p, off), 1.0, 1e-12);
  p.boomerang.handedness = Handedness::kLeft;  // its rule is to the left of the wind
  EXPECT_NEAR(TypicalThrowDistance(p, rules),
              2 * ThrowersRules::kDirectionDeg / ThrowersRules::kDirectionScaleDeg, 1e-12);
  p.environment.wind_speed = 0.0;  // in calm air the direction does not count
  EXPECT_NEAR(TypicalThrowDistance(p, rules), 0.0, 1e-12);
}

TEST(FamilyChoice, EachPreferencePicksTheMemberItPromises) {
  const ProblemFile file = WindProblemNearItsAnswer();
  const Problem& p = file.problem;
  FamilyOptions o = OptionsFor(file);
  o.max_members = 8;  // the choice among any members
  const ReturnFamilySummary f = TraceReturnFamily(p, o);
  ASSERT_TRUE(f.HasMembers());
  ASSERT_GT(f.members.size(), 1u);
  EXPECT_EQ(PreferredMember(f, FamilyPreference::kFirstFound), f.start_member);
  const ReturnFamilyMember& gentle =
      f.members[PreferredMember(f, FamilyPreference::kGentlestCatch)];
  const ReturnFamilyMember& typical =
      f.members[PreferredMember(f, FamilyPreference::kTypicalThrow)];
  const ReturnFamilyMember& forgiving =
      f.members[PreferredMember(f, FamilyPreference::kMostForgiving)];
  for (const ReturnFamilyMember& m : f.members) {
    EXPECT_LE(gentle.flight.return_point.ground_speed, m.flight.return_point.ground_speed);
    EXPECT_LE(TypicalThrowDistance(p, typical.throw_parameters),
              TypicalThrowDistance(p, m.throw_parameters));
    EXPECT_LE(forgiving.forgiveness.linearized_miss, m.forgiveness.linearized_miss);
  }
}

// objective.prefer makes optimize report the family's best member by the criterion: a return
// within the tolerance that meets the constraints, no faster at the catch than the search's own
// answer; first_found traces nothing.
TEST(FamilyChoice, OptimizeReportsThePreferredMember) {
  // The polish alone, from near the answer: the family stage follows any search.
  ProblemFile file = WindProblemNearItsAnswer();
  Problem& p = file.problem;
  file.optimizer.global_algorithm = GlobalAlgorithm::kNone;
  // The family stage's own wall-clock limit (300 s by default) lifted too, as OptionsFor does:
  // binding on a slow machine it would cut the tracing and change the member reported.
  const FamilyOptions family = OptionsFor(file);
  const OptimizationSummary first = Optimize(p, file.optimizer, file.dispersion, family);
  ASSERT_TRUE(first.IsConverged()) << first.FullReport();
  EXPECT_FALSE(first.family.has_value());
  p.objective.prefer = FamilyPreference::kGentlestCatch;
  const OptimizationSummary s = Optimize(p, file.optimizer, file.dispersion, family);
  ASSERT_EQ(s.termination_type, TerminationType::kConverged) << s.FullReport();
  ASSERT_TRUE(s.family.has_value());
  EXPECT_GT(s.family->members, 1);
  EXPECT_LE(s.miss_distance, file.optimizer.return_tolerance_m);
  EXPECT_EQ(s.constraint_violations, "");
  EXPECT_LE(s.flight.return_point.ground_speed, first.flight.return_point.ground_speed);
  Problem again = p;
  again.throw_parameters = s.best_throw;
  EXPECT_EQ(Simulate(again).return_point.miss_distance, s.miss_distance);
  // The search's answer is kept beside it.
  EXPECT_EQ(s.family->first_found.azimuth, first.best_throw.azimuth);
}

}  // namespace
}  // namespace boomerang
