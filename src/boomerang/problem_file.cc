#include "boomerang/problem_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>

#include "boomerang/airfoil_polar.h"
#include "boomerang/optimizer_options.h"
#include "boomerang/planform.h"
#include "boomerang/spelling_suggestion.h"
#include "boomerang/throw_parameter_units.h"
#include "boomerang/throw_state.h"
#include "boomerang/units.h"

namespace boomerang {
namespace {

using internal::BoundedEditDistance;
using internal::Closest;
using internal::kMaxQuotedCharacters;
using internal::kMaxTypoDistance;
using internal::ShortenedForMessage;

enum class Kind {
  kNumber,    // A float or an integer (never a boolean), finite, in range.
  kInteger,   // An integer only: a count, where 2.5 would be a mistake rather than a value.
  kChoice,    // One of a fixed list of strings.
  kText,      // Any string.
  kVector3,   // An array of exactly three numbers, each with its own range.
  kInterval,  // An array [lower, upper] of two numbers in one range, with lower < upper.
  kArmList,   // An array of tables ([[boomerang.arms]]), each checked against ArmKeys().
  kBoolean,   // true or false (never 0 or 1).
};

// A closed or half-open interval; messages print an open end with ( and a closed one with [.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;

  bool Contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  // For an integer key: compared as integers, since converting 2^53 + 1 to a double would round
  // it onto the bound 2^53. The bounds of integer ranges are whole and at most 2^53 in size, so
  // they convert exactly.
  bool ContainsInteger(std::int64_t v) const {
    const auto lo_int = static_cast<std::int64_t>(lo);
    const auto hi_int = static_cast<std::int64_t>(hi);
    return (lo_open ? v > lo_int : v >= lo_int) && (hi_open ? v < hi_int : v <= hi_int);
  }
};

constexpr Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
// For sizes and steps where zero would divide by zero or never advance.
constexpr Range AboveZero(double hi) { return {0.0, hi, true, false}; }

// A key's value as written, in file units; the setter converts.
struct Value {
  double number = 0.0;
  std::int64_t integer = 0;
  bool boolean = false;
  std::string text;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  std::vector<ArmSpec> arms;
};

using Setter = void (*)(ProblemFile&, const Value&);

struct KeySpec {
  std::string_view section;  // Dotted table path ("throw", "optimize.bounds"); "" = top level.
  std::string_view name;
  Kind kind = Kind::kNumber;
  std::string_view unit;          // As written in the file; "" when dimensionless.
  std::array<Range, 3> ranges{};  // [0] for a scalar; one per vector element.
  std::array<std::string_view, 3> element_names{};  // kVector3 only, for messages.
  std::vector<std::string_view> choices;            // kChoice only.
  std::optional<Value> default_value;  // nullopt: optional, the Problem field stays unset.
  Setter set = nullptr;                // nullptr: accepted and ignored.
};

KeySpec Number(std::string_view section, std::string_view name, std::string_view unit, Range range,
               double default_value, Setter set) {
  KeySpec spec;
  spec.section = section;
  spec.name = name;
  spec.kind = Kind::kNumber;
  spec.unit = unit;
  spec.ranges = {range, range, range};
  spec.default_value = Value{};
  spec.default_value->number = default_value;
  spec.set = set;
  return spec;
}

KeySpec Integer(std::string_view section, std::string_view name, Range range,
                std::int64_t default_value, Setter set) {
  KeySpec spec = Number(section, name, "", range, 0.0, set);
  spec.kind = Kind::kInteger;
  spec.default_value->integer = default_value;
  return spec;
}

KeySpec Choice(std::string_view section, std::string_view name,
               std::vector<std::string_view> choices, std::string_view default_value, Setter set) {
  KeySpec spec;
  spec.section = section;
  spec.name = name;
  spec.kind = Kind::kChoice;
  spec.choices = std::move(choices);
  spec.default_value = Value{};
  spec.default_value->text = default_value;
  spec.set = set;
  return spec;
}

KeySpec Boolean(std::string_view section, std::string_view name, bool default_value, Setter set) {
  KeySpec spec;
  spec.section = section;
  spec.name = name;
  spec.kind = Kind::kBoolean;
  spec.default_value = Value{};
  spec.default_value->boolean = default_value;
  spec.set = set;
  return spec;
}

KeySpec Text(std::string_view section, std::string_view name, Setter set) {
  KeySpec spec;
  spec.section = section;
  spec.name = name;
  spec.kind = Kind::kText;
  spec.set = set;
  return spec;
}

// A number whose absence means "not set" (an optional constraint): no default.
KeySpec OptionalNumber(std::string_view section, std::string_view name, std::string_view unit,
                       Range range, Setter set) {
  KeySpec spec = Number(section, name, unit, range, 0.0, set);
  spec.default_value.reset();
  return spec;
}

// A free parameter's bounds: absent means the parameter is fixed.
KeySpec Interval(std::string_view section, std::string_view name, std::string_view unit,
                 Range range, Setter set) {
  KeySpec spec = OptionalNumber(section, name, unit, range, set);
  spec.kind = Kind::kInterval;
  return spec;
}

// Vectors have no default: the Problem field is an optional whose absence means something.
KeySpec Vector3(std::string_view section, std::string_view name, std::string_view unit,
                std::array<std::string_view, 3> element_names, std::array<Range, 3> ranges,
                Setter set) {
  KeySpec spec;
  spec.section = section;
  spec.name = name;
  spec.kind = Kind::kVector3;
  spec.unit = unit;
  spec.ranges = ranges;
  spec.element_names = element_names;
  spec.set = set;
  return spec;
}

// [[boomerang.arms]]: the keys of one arm's table, with its own defaults; length and root_chord
// must be given.
struct ArmKey {
  std::string_view name;
  std::string_view unit;
  Range range;
  std::optional<double> default_value;  // nullopt: required
  void (*set)(ArmSpec&, double);
};

const std::vector<ArmKey>& ArmKeys() {
  static const std::vector<ArmKey> keys = {
      {"root_x", "m", Closed(-10, 10), 0.0, [](ArmSpec& a, double v) { a.root.x() = v; }},
      {"root_y", "m", Closed(-10, 10), 0.0, [](ArmSpec& a, double v) { a.root.y() = v; }},
      {"direction_deg", "deg", Closed(-360, 360), 0.0,
       [](ArmSpec& a, double v) { a.direction = DegreesToRadians(v); }},
      {"length", "m", Closed(0.001, 10), std::nullopt, [](ArmSpec& a, double v) { a.length = v; }},
      {"root_chord", "m", Closed(0.0005, 2), std::nullopt,
       [](ArmSpec& a, double v) { a.root_chord = a.tip_chord = v; }},
      // After root_chord, which sets both chords of an untapered arm.
      {"tip_chord", "m", Closed(0.0005, 2), std::nullopt,
       [](ArmSpec& a, double v) { a.tip_chord = v; }},
      {"coning_deg", "deg", Closed(-45, 45), 0.0,
       [](ArmSpec& a, double v) { a.coning = DegreesToRadians(v); }},
      {"pitch_deg", "deg", Closed(-45, 45), 0.0,
       [](ArmSpec& a, double v) { a.pitch = DegreesToRadians(v); }},
  };
  return keys;
}

KeySpec ArmList(std::string_view section, std::string_view name, Setter set) {
  KeySpec spec;
  spec.section = section;
  spec.name = name;
  spec.kind = Kind::kArmList;
  spec.set = set;
  return spec;
}

void SetBounds(ProblemFile& p, ThrowParameter parameter, const Value& v, double to_si) {
  p.problem.optimization.bounds[static_cast<int>(parameter)] =
      ParameterBounds{v.vector.x() * to_si, v.vector.y() * to_si};
}

// The keys of the throw parameters, in [throw] and in [optimize.bounds], from the one table of
// their names and units (throw_parameter_units.h): the range a file may give (the same for a
// throw and for its bounds) and the [throw] defaults, in file units, in ThrowParameter's order.
constexpr std::array<Range, kThrowParameterCount> kThrowParameterRanges = {
    AboveZero(1000),  // release height: a release at or below the ground has nothing to fly
    Closed(0, 200),    Closed(-90, 90),   Closed(-360, 360), Closed(-180, 180),
    Closed(-100, 100), Closed(-360, 360), Closed(-90, 90),
};
constexpr std::array<double, kThrowParameterCount> kThrowParameterDefaults = {1.5, 25.0, 0.0, 0.0,
                                                                              0.0, 10.0, 0.0, 0.0};

template <std::size_t I>
void SetThrowParameter(ProblemFile& p, const Value& v) {
  ThrowVector<double> t = ToThrowVector(p.problem.throw_parameters);
  t[I] = v.number * kThrowParameterNames[I].unit.si_per_unit;
  SetFromThrowVector(t, &p.problem.throw_parameters);
}

template <std::size_t I>
void SetThrowParameterBounds(ProblemFile& p, const Value& v) {
  SetBounds(p, kThrowParameterNames[I].parameter, v, kThrowParameterNames[I].unit.si_per_unit);
}

template <std::size_t... I>
void AppendThrowParameterKeys(std::string_view section, bool bounds, std::vector<KeySpec>* schema,
                              std::index_sequence<I...>) {
  (schema->push_back(
       bounds
           ? Interval(section, kThrowParameterNames[I].key, kThrowParameterNames[I].unit.name,
                      kThrowParameterRanges[I], &SetThrowParameterBounds<I>)
           : Number(section, kThrowParameterNames[I].key, kThrowParameterNames[I].unit.name,
                    kThrowParameterRanges[I], kThrowParameterDefaults[I], &SetThrowParameter<I>)),
   ...);
}

// The schema: one line per key, in the order the documentation and the messages list them.
// Sections, "valid keys" lists, defaults and --set all follow from this table, so adding a
// section (e.g. [optimize] and [optimize.bounds]) is one line per key here, with section
// "optimize" or "optimize.bounds", and nothing else. Ranges and defaults are in file units (the
// unit column); the setters convert to the Problem's SI units and radians. The defaults must
// equal a default-constructed Problem's (a test checks).
std::vector<KeySpec> MakeSchema() {
  using P = ProblemFile;
  using V = Value;
  std::vector<KeySpec> schema = {
      Text("", "description", [](P& p, const V& v) { p.problem.description = v.text; }),

      Choice("boomerang", "shape", {"two_wing", "v_shape", "tri_blade", "cross", "arms"},
             "two_wing",
             [](P& p, const V& v) {
               const std::pair<std::string_view, PlanformKind> kinds[] = {
                   {"two_wing", PlanformKind::kTwoWing},
                   {"v_shape", PlanformKind::kVShape},
                   {"tri_blade", PlanformKind::kTriBlade},
                   {"cross", PlanformKind::kCross},
                   {"arms", PlanformKind::kArms}};
               for (const auto& [name, kind] : kinds) {
                 if (v.text == name) p.problem.boomerang.planform = kind;
               }
             }),
      Choice("boomerang", "handedness", {"right", "left"}, "right",
             [](P& p, const V& v) {
               p.problem.boomerang.handedness =
                   v.text == "left" ? Handedness::kLeft : Handedness::kRight;
             }),
      Number("boomerang", "arm_length", "m", Closed(0.001, 10), 0.40,
             [](P& p, const V& v) { p.problem.boomerang.arm_length = v.number; }),
      Number("boomerang", "arm_width", "m", Closed(0.0005, 2), 0.05,
             [](P& p, const V& v) { p.problem.boomerang.arm_width = v.number; }),
      OptionalNumber("boomerang", "tip_chord", "m", Closed(0.0005, 2),
                     [](P& p, const V& v) { p.problem.boomerang.tip_chord = v.number; }),
      Number("boomerang", "thickness", "m", Closed(0.0001, 0.2), 0.004,
             [](P& p, const V& v) { p.problem.boomerang.thickness = v.number; }),
      Number("boomerang", "areal_density", "kg/m^2", AboveZero(100), 2.56,
             [](P& p, const V& v) { p.problem.boomerang.areal_density = v.number; }),
      Number("boomerang", "fold_angle_deg", "deg", Closed(45, 170), 120.0,
             [](P& p, const V& v) { p.problem.boomerang.fold_angle = DegreesToRadians(v.number); }),
      Number("boomerang", "coning_deg", "deg", Closed(-45, 45), 0.0,
             [](P& p, const V& v) { p.problem.boomerang.coning = DegreesToRadians(v.number); }),
      Number("boomerang", "arm_pitch_deg", "deg", Closed(-45, 45), 0.0,
             [](P& p, const V& v) { p.problem.boomerang.arm_pitch = DegreesToRadians(v.number); }),
      ArmList("boomerang", "arms", [](P& p, const V& v) { p.problem.boomerang.arms = v.arms; }),
      OptionalNumber("boomerang", "mass", "kg", AboveZero(100),
                     [](P& p, const V& v) { p.problem.boomerang.mass = v.number; }),
      Vector3("boomerang", "inertia_diagonal", "kg m^2", {"Ixx", "Iyy", "Izz"},
              {AboveZero(100), AboveZero(100), AboveZero(100)},
              [](P& p, const V& v) {
                Eigen::Matrix3d inertia =
                    p.problem.boomerang.inertia.value_or(Eigen::Matrix3d::Zero());
                inertia.diagonal() = v.vector;
                p.problem.boomerang.inertia = inertia;
              }),
      Vector3("boomerang", "inertia_products", "kg m^2", {"Ixy", "Ixz", "Iyz"},
              {Closed(-100, 100), Closed(-100, 100), Closed(-100, 100)},
              [](P& p, const V& v) {
                Eigen::Matrix3d inertia =
                    p.problem.boomerang.inertia.value_or(Eigen::Matrix3d::Zero());
                inertia(0, 1) = inertia(1, 0) = v.vector.x();
                inertia(0, 2) = inertia(2, 0) = v.vector.y();
                inertia(1, 2) = inertia(2, 1) = v.vector.z();
                p.problem.boomerang.inertia = inertia;
              }),

      Choice("aerodynamics", "model", {"paper", "blade_element", "averaged"}, "paper",
             [](P& p, const V& v) {
               p.problem.aerodynamics.model = v.text == "blade_element"
                                                  ? AerodynamicModel::kBladeElement
                                              : v.text == "averaged" ? AerodynamicModel::kAveraged
                                                                     : AerodynamicModel::kPaper;
             }),
      Number("aerodynamics", "lift_coefficient", "", Closed(-3, 3), 0.4,
             [](P& p, const V& v) { p.problem.aerodynamics.lift_coefficient = v.number; }),
      Number("aerodynamics", "drag_coefficient", "", Closed(0, 10), 0.1,
             [](P& p, const V& v) { p.problem.aerodynamics.drag_coefficient = v.number; }),
      Choice("aerodynamics", "lift_curve", {"constant", "hess"}, "constant",
             [](P& p, const V& v) {
               p.problem.aerodynamics.lift_curve =
                   v.text == "hess" ? LiftCurve::kHess : LiftCurve::kConstant;
             }),
      Choice(
          "aerodynamics", "polar", PolarKindNames(), ToString(PolarKind::kAzuma2004),
          [](P& p, const V& v) { StringToPolarKind(v.text, &p.problem.aerodynamics.polar.kind); }),
      // Read after the file is validated, relative to the problem file's directory.
      Text("aerodynamics", "polar_file",
           [](P& p, const V& v) { p.problem.aerodynamics.polar.table.source = v.text; }),
      Number("aerodynamics", "polar_cl0", "", Closed(-3, 3), 0.40,
             [](P& p, const V& v) { p.problem.aerodynamics.polar.lift_at_zero = v.number; }),
      Number("aerodynamics", "polar_lift_slope_per_rad", "1/rad", Closed(0, 20), 5.74,
             [](P& p, const V& v) { p.problem.aerodynamics.polar.lift_slope = v.number; }),
      Number("aerodynamics", "polar_cd0", "", Closed(0, 5), 0.028,
             [](P& p, const V& v) { p.problem.aerodynamics.polar.drag_minimum = v.number; }),
      Number("aerodynamics", "polar_drag_factor", "", Closed(0, 10), 0.0,
             [](P& p, const V& v) { p.problem.aerodynamics.polar.drag_factor = v.number; }),
      Number("aerodynamics", "polar_stall_deg", "deg", Closed(1, 60), 5.0,
             [](P& p, const V& v) {
               p.problem.aerodynamics.polar.stall_angle = DegreesToRadians(v.number);
             }),
      Number("aerodynamics", "polar_stall_blend_deg", "deg", Closed(1, 45), 1.0,
             [](P& p, const V& v) {
               p.problem.aerodynamics.polar.stall_blend = DegreesToRadians(v.number);
             }),
      Integer("aerodynamics", "stations_per_arm", Closed(1, 64), 8,
              [](P& p, const V& v) {
                p.problem.aerodynamics.stations_per_arm = static_cast<int>(v.integer);
              }),
      Boolean("aerodynamics", "tip_loss", true,
              [](P& p, const V& v) { p.problem.aerodynamics.tip_loss = v.boolean; }),
      Choice("aerodynamics", "inflow", InflowModelNames(), ToString(InflowModel::kDynamic),
             [](P& p, const V& v) { StringToInflowModel(v.text, &p.problem.aerodynamics.inflow); }),
      Number("aerodynamics", "load_line_chord_fraction", "", Closed(0, 1), 0.25,
             [](P& p, const V& v) { p.problem.aerodynamics.load_line_chord_fraction = v.number; }),
      Integer("aerodynamics", "averaged_phases", Closed(3, 64), 8,
              [](P& p, const V& v) {
                p.problem.aerodynamics.averaged_phases = static_cast<int>(v.integer);
              }),

      Number("environment", "air_density", "kg/m^3", Closed(0, 10), 1.225,
             [](P& p, const V& v) { p.problem.environment.air_density = v.number; }),
      Number("environment", "gravity", "m/s^2", Closed(0, 100), 9.81,
             [](P& p, const V& v) { p.problem.environment.gravity = v.number; }),
      Number("environment", "wind_speed", "m/s", Closed(0, 50), 0.0,
             [](P& p, const V& v) { p.problem.environment.wind_speed = v.number; }),
      Number(
          "environment", "wind_from_deg", "deg", Closed(-360, 360), 0.0,
          [](P& p, const V& v) { p.problem.environment.wind_from = DegreesToRadians(v.number); }),
      Choice("environment", "wind_profile", {"uniform", "power_law"}, "uniform",
             [](P& p, const V& v) {
               p.problem.environment.wind_profile =
                   v.text == "power_law" ? WindProfile::kPowerLaw : WindProfile::kUniform;
             }),
      Number("environment", "wind_reference_height", "m", AboveZero(1000), 10.0,
             [](P& p, const V& v) { p.problem.environment.wind_reference_height = v.number; }),
      Number("environment", "wind_exponent", "", Closed(0, 1), 0.14,
             [](P& p, const V& v) { p.problem.environment.wind_exponent = v.number; }),

  };
  // [throw]: one key per throw parameter (kThrowParameterNames).
  AppendThrowParameterKeys("throw", false, &schema,
                           std::make_index_sequence<kThrowParameterCount>());
  schema.insert(
      schema.end(),
      {
          Vector3("throw", "attitude_zxz_deg", "deg", {"beta", "i", "theta"},
                  {Closed(-360, 360), Closed(0, 180), Closed(-360, 360)},
                  [](P& p, const V& v) {
                    p.problem.throw_parameters.attitude_zxz = Eigen::Vector3d(
                        DegreesToRadians(v.vector.x()), DegreesToRadians(v.vector.y()),
                        DegreesToRadians(v.vector.z()));
                  }),

          Choice("simulation", "integrator", {"rk4", "dopri5"}, "dopri5",
                 [](P& p, const V& v) {
                   p.problem.simulation.integrator =
                       v.text == "rk4" ? IntegratorType::kRk4 : IntegratorType::kDormandPrince5;
                 }),
          Number("simulation", "time_step", "s", AboveZero(1), 0.001,
                 [](P& p, const V& v) { p.problem.simulation.time_step = v.number; }),
          Number("simulation", "tolerance", "", Closed(1e-14, 1e-2), 1e-8,
                 [](P& p, const V& v) { p.problem.simulation.tolerance = v.number; }),
          Number("simulation", "max_time", "s", AboveZero(3600), 20.0,
                 [](P& p, const V& v) { p.problem.simulation.max_time = v.number; }),
          Number("simulation", "output_interval", "s", AboveZero(60), 0.01,
                 [](P& p, const V& v) { p.problem.simulation.output_interval = v.number; }),
          Integer("simulation", "max_steps", Closed(1, 1'000'000'000), 2'000'000,
                  [](P& p, const V& v) {
                    p.problem.simulation.max_steps = static_cast<long>(v.integer);
                  }),
          OptionalNumber("simulation", "max_wall_time_s", "s", AboveZero(86400),
                         [](P& p, const V& v) { p.problem.simulation.max_wall_time = v.number; }),

          Vector3("objective", "catch_point", "m", {"x", "y", "z"},
                  {Closed(-10000, 10000), Closed(-10000, 10000), Closed(-10000, 10000)},
                  [](P& p, const V& v) { p.problem.objective.catch_point = v.vector; }),
          Number("objective", "catch_speed_weight", "s", Closed(0, 100), 0.0,
                 [](P& p, const V& v) { p.problem.objective.catch_speed_weight = v.number; }),
          Boolean("objective", "robust", false,
                  [](P& p, const V& v) { p.problem.objective.robust = v.boolean; }),
          // Each robust sample is one more flight per evaluation (a ~20 ms Jet flight in the local
          // stage): keep it moderate.
          Integer("objective", "robust_samples", Closed(1, 256), 16,
                  [](P& p, const V& v) {
                    p.problem.objective.robust_samples = static_cast<int>(v.integer);
                  }),
          Choice("objective", "robust_measure",
                 {ToString(RobustMeasure::kMeanSquaredMiss),
                  ToString(RobustMeasure::kCatchProbability)},
                 ToString(RobustMeasure::kMeanSquaredMiss),
                 [](P& p, const V& v) {
                   p.problem.objective.robust_measure =
                       v.text == ToString(RobustMeasure::kCatchProbability)
                           ? RobustMeasure::kCatchProbability
                           : RobustMeasure::kMeanSquaredMiss;
                 }),
          Choice("objective", "prefer", FamilyPreferenceNames(),
                 ToString(FamilyPreference::kFirstFound),
                 [](P& p, const V& v) {
                   StringToFamilyPreference(v.text, &p.problem.objective.prefer);
                 }),

          // [optimize]: constraints (into Problem::optimization) and solver settings (into
          // ProblemFile::optimizer, the OptimizerOptions for Optimize).
          Number("optimize", "min_range", "m", Closed(0, 1000), 10.0,
                 [](P& p, const V& v) { p.problem.optimization.min_range = v.number; }),
          OptionalNumber("optimize", "max_height", "m", AboveZero(1000),
                         [](P& p, const V& v) { p.problem.optimization.max_height = v.number; }),
          OptionalNumber(
              "optimize", "min_flight_time", "s", Closed(0, 3600),
              [](P& p, const V& v) { p.problem.optimization.min_flight_time = v.number; }),
          OptionalNumber(
              "optimize", "max_catch_speed", "m/s", Closed(0, 200),
              [](P& p, const V& v) { p.problem.optimization.max_catch_speed = v.number; }),
          Choice("optimize", "global_algorithm", GlobalAlgorithmNames(), "GN_DIRECT_L",
                 [](P& p, const V& v) {
                   StringToGlobalAlgorithm(v.text, &p.optimizer.global_algorithm);
                 }),
          Choice("optimize", "mlsl_local_algorithm", MlslLocalAlgorithmNames(), "LN_BOBYQA",
                 [](P& p, const V& v) {
                   StringToMlslLocalAlgorithm(v.text, &p.optimizer.mlsl_local_algorithm);
                 }),
          Integer(
              "optimize", "max_evaluations", Closed(1, 100'000'000), 1500,
              [](P& p, const V& v) { p.optimizer.max_evaluations = static_cast<long>(v.integer); }),
          Number("optimize", "global_stage_tolerance", "", Closed(1e-14, 1e-2), 1e-3,
                 [](P& p, const V& v) { p.optimizer.global_stage_tolerance = v.number; }),
          Number("optimize", "local_stage_tolerance", "", Closed(1e-14, 1e-2), 3e-6,
                 [](P& p, const V& v) { p.optimizer.local_stage_tolerance = v.number; }),
          Number("optimize", "max_time_s", "s", AboveZero(86400), 60.0,
                 [](P& p, const V& v) { p.optimizer.max_time_s = v.number; }),
          Integer(
              "optimize", "seed", Closed(0, kLargestSeed), 1,
              [](P& p, const V& v) { p.optimizer.seed = static_cast<std::uint64_t>(v.integer); }),
          Choice("optimize", "local", {"ceres", "none"}, "ceres",
                 [](P& p, const V& v) { StringToLocalStage(v.text, &p.optimizer.local); }),
          Integer("optimize", "max_local_iterations", Closed(1, 10000), 50,
                  [](P& p, const V& v) {
                    p.optimizer.max_local_iterations = static_cast<int>(v.integer);
                  }),
          Number("optimize", "tolerance", "m", AboveZero(100), 0.01,
                 [](P& p, const V& v) { p.optimizer.tolerance = v.number; }),
          Boolean("optimize", "averaged_global_stage", false,
                  [](P& p, const V& v) { p.optimizer.averaged_global_stage = v.boolean; }),
          Integer("optimize", "num_starts", Closed(1, 64), 2,
                  [](P& p, const V& v) { p.optimizer.num_starts = static_cast<int>(v.integer); }),
          Integer("optimize", "num_threads", Closed(1, 256), 2,
                  [](P& p, const V& v) { p.optimizer.num_threads = static_cast<int>(v.integer); }),

      });
  // [optimize.bounds]: [lower, upper] in the units of the [throw] key of the same name.
  AppendThrowParameterKeys("optimize.bounds", true, &schema,
                           std::make_index_sequence<kThrowParameterCount>());
  schema.insert(
      schema.end(),
      {

          // [dispersion]: standard deviations of the throw-to-throw scatter (docs/dispersion.md),
          // in the unit their name ends with.
          Number("dispersion", "release_height_sd_m", "m", Closed(0, 10), 0.0,
                 [](P& p, const V& v) { p.dispersion.release_height_sd = v.number; }),
          Number("dispersion", "speed_sd_m_per_s", "m/s", Closed(0, 50), 0.0,
                 [](P& p, const V& v) { p.dispersion.speed_sd = v.number; }),
          Number("dispersion", "elevation_sd_deg", "deg", Closed(0, 45), 0.0,
                 [](P& p, const V& v) { p.dispersion.elevation_sd = DegreesToRadians(v.number); }),
          Number("dispersion", "azimuth_sd_deg", "deg", Closed(0, 45), 0.0,
                 [](P& p, const V& v) { p.dispersion.azimuth_sd = DegreesToRadians(v.number); }),
          Number("dispersion", "layover_sd_deg", "deg", Closed(0, 45), 0.0,
                 [](P& p, const V& v) { p.dispersion.layover_sd = DegreesToRadians(v.number); }),
          Number("dispersion", "pitch_sd_deg", "deg", Closed(0, 45), 0.0,
                 [](P& p, const V& v) { p.dispersion.pitch_sd = DegreesToRadians(v.number); }),
          Number("dispersion", "spin_sd_rev_per_s", "rev/s", Closed(0, 50), 0.0,
                 [](P& p, const V& v) {
                   p.dispersion.spin_rate_sd = RevPerSecondToRadPerSecond(v.number);
                 }),
          Number("dispersion", "wind_speed_sd_m_per_s", "m/s", Closed(0, 20), 0.0,
                 [](P& p, const V& v) { p.dispersion.wind_speed_sd = v.number; }),
          Number("dispersion", "wind_direction_sd_deg", "deg", Closed(0, 180), 0.0,
                 [](P& p, const V& v) {
                   p.dispersion.wind_direction_sd = DegreesToRadians(v.number);
                 }),
          Number("dispersion", "gust_horizontal_sd_m_per_s", "m/s", Closed(0, 20), 0.0,
                 [](P& p, const V& v) { p.dispersion.gust_horizontal_sd = v.number; }),
          Number("dispersion", "gust_vertical_sd_m_per_s", "m/s", Closed(0, 20), 0.0,
                 [](P& p, const V& v) { p.dispersion.gust_vertical_sd = v.number; }),
          Integer("dispersion", "samples", Closed(1, kMaxDispersionSamples), 1000,
                  [](P& p, const V& v) { p.dispersion.samples = static_cast<int>(v.integer); }),
          Integer(
              "dispersion", "seed", Closed(0, kLargestSeed), 1,
              [](P& p, const V& v) { p.dispersion.seed = static_cast<std::uint64_t>(v.integer); }),
          Number("dispersion", "catch_radius_m", "m", AboveZero(100), 2.0,
                 [](P& p, const V& v) { p.dispersion.catch_radius = v.number; }),

          // [family]: how `boomerang family` and objective.prefer trace the family of returns
          // (docs/optimizer.md). Steps in box units: each free parameter scaled to [0, 1] over its
          // bounds.
          Number("family", "step", "", AboveZero(1), 0.02,
                 [](P& p, const V& v) { p.family.initial_step = v.number; }),
          Number("family", "min_step", "", AboveZero(1), 1e-4,
                 [](P& p, const V& v) { p.family.min_step = v.number; }),
          Number("family", "max_step", "", AboveZero(1), 0.05,
                 [](P& p, const V& v) { p.family.max_step = v.number; }),
          Number("family", "max_turn_deg", "deg", AboveZero(45), 15.0,
                 [](P& p, const V& v) { p.family.max_turn = DegreesToRadians(v.number); }),
          Integer("family", "max_members", Closed(1, 100'000), 200,
                  [](P& p, const V& v) { p.family.max_members = static_cast<int>(v.integer); }),
          Integer("family", "mesh_values", Closed(1, 20), 3,
                  [](P& p, const V& v) { p.family.mesh_values = static_cast<int>(v.integer); }),
          Number("family", "mesh_spacing", "", AboveZero(1), 0.1,
                 [](P& p, const V& v) { p.family.mesh_spacing = v.number; }),
          Integer(
              "family", "dispersion_samples", Closed(0, 100'000), 200,
              [](P& p, const V& v) { p.family.dispersion_samples = static_cast<int>(v.integer); }),
          Number("family", "max_time_s", "s", AboveZero(86400), 300.0,
                 [](P& p, const V& v) { p.family.max_time_s = v.number; }),
      });
  return schema;
}

const std::vector<KeySpec>& Schema() {
  static const std::vector<KeySpec> schema = MakeSchema();
  return schema;
}

// Keys that describe the same thing in two ways: giving both would leave one silently ignored.
struct Conflict {
  std::string_view key;
  std::vector<std::string_view> others;
  std::string_view reason;
};

const std::vector<Conflict>& Conflicts() {
  static const std::vector<Conflict> conflicts = {
      {"boomerang.mass",
       {"boomerang.areal_density"},
       "a measured mass replaces the areal density (it is spread uniformly over the planform); "
       "give one of them"},
      {"throw.attitude_zxz_deg",
       {"throw.layover_deg", "throw.spin_phase_deg", "throw.pitch_deg"},
       "both give the attitude at release; use either attitude_zxz_deg or layover_deg, "
       "spin_phase_deg and pitch_deg"},
      {"throw.attitude_zxz_deg",
       {"optimize.bounds.layover_deg", "optimize.bounds.spin_phase_deg",
        "optimize.bounds.pitch_deg"},
       "with attitude_zxz_deg the layover, spin phase and pitch have no effect, so they cannot "
       "be free; give the attitude by layover_deg, spin_phase_deg and pitch_deg to optimize it"},
      {"throw.attitude_zxz_deg",
       {"dispersion.layover_sd_deg", "dispersion.pitch_sd_deg"},
       "with attitude_zxz_deg the layover and pitch have no effect, so they cannot scatter; give "
       "the attitude by layover_deg and pitch_deg to disperse them"},
  };
  return conflicts;
}

// Keys that some settings of other keys make pointless: a file that gives one of them expects it
// to matter, so it is refused with the reason rather than silently ignored.
struct IneffectiveKey {
  std::string_view key;
  bool (*ineffective)(const Problem&);
  std::string_view reason;
};

bool IsPaperModel(const Problem& p) { return p.aerodynamics.model == AerodynamicModel::kPaper; }

const std::vector<IneffectiveKey>& IneffectiveKeys() {
  using P = Problem;
  static const auto not_paper = [](const P& p) { return !IsPaperModel(p); };
  static const auto not_hess = [](const P& p) {
    return !IsPaperModel(p) && p.aerodynamics.polar.kind != PolarKind::kHess;
  };
  // C_L0 belongs to the analytic polars that have one, C_D0 to those that have a minimum drag;
  // a table (built in or a file) has its own.
  static const auto no_cl0 = [](const P& p) {
    const PolarKind k = p.aerodynamics.polar.kind;
    return k != PolarKind::kHess && k != PolarKind::kConstant;
  };
  static const auto no_cd0 = [](const P& p) {
    const PolarKind k = p.aerodynamics.polar.kind;
    return k == PolarKind::kTable || k == PolarKind::kAzuma2004;
  };
  static const auto built_in_tapered = [](const P& p) {
    return p.boomerang.planform == PlanformKind::kTwoWing ||
           p.boomerang.planform == PlanformKind::kArms;
  };
  static const std::string_view kPaperOnly =
      "with a blade-element model (the paper model's coefficient; the blade elements take the "
      "polar_ keys)";
  static const std::string_view kBladeOnly =
      "with the paper model (it applies to aerodynamics.model = \"blade_element\" or "
      "\"averaged\")";
  static const std::string_view kHessOnly = "unless aerodynamics.polar = \"hess\"";
  static const std::vector<IneffectiveKey> keys = {
      {"aerodynamics.lift_coefficient", not_paper, kPaperOnly},
      {"aerodynamics.drag_coefficient", not_paper, kPaperOnly},
      {"aerodynamics.lift_curve", not_paper, kPaperOnly},
      {"boomerang.thickness", not_paper,
       "with a blade-element model (only the paper model's drag uses it)"},
      {"aerodynamics.polar", IsPaperModel, kBladeOnly},
      {"aerodynamics.polar_cl0", IsPaperModel, kBladeOnly},
      {"aerodynamics.polar_cl0", no_cl0,
       "unless aerodynamics.polar = \"hess\" or \"constant\" (a table has its own lift)"},
      {"aerodynamics.polar_cd0", IsPaperModel, kBladeOnly},
      {"aerodynamics.polar_cd0", no_cd0,
       "unless aerodynamics.polar = \"hess\", \"flat_plate\" or \"constant\" (a table has its "
       "own drag)"},
      {"aerodynamics.stations_per_arm", IsPaperModel, kBladeOnly},
      {"aerodynamics.tip_loss", IsPaperModel, kBladeOnly},
      {"aerodynamics.inflow",
       [](const P& p) { return p.aerodynamics.model != AerodynamicModel::kBladeElement; },
       "unless aerodynamics.model = \"blade_element\" (the paper model has no wake; the averaged "
       "model's table is of the undisturbed air)"},
      {"aerodynamics.load_line_chord_fraction", IsPaperModel, kBladeOnly},
      {"aerodynamics.averaged_phases",
       [](const P& p) { return p.aerodynamics.model != AerodynamicModel::kAveraged; },
       "unless aerodynamics.model = \"averaged\""},
      {"aerodynamics.polar_lift_slope_per_rad", not_hess, kHessOnly},
      {"aerodynamics.polar_drag_factor", not_hess, kHessOnly},
      {"aerodynamics.polar_stall_deg", not_hess, kHessOnly},
      {"aerodynamics.polar_stall_blend_deg", not_hess, kHessOnly},
      {"boomerang.fold_angle_deg",
       [](const P& p) { return p.boomerang.planform != PlanformKind::kVShape; },
       "unless boomerang.shape = \"v_shape\""},
      {"boomerang.tip_chord", built_in_tapered,
       "with this shape (two_wing is untapered; the arms of \"arms\" have their own)"},
      {"boomerang.coning_deg", built_in_tapered,
       "with this shape (two_wing is flat; the arms of \"arms\" have their own)"},
      {"boomerang.arm_pitch_deg", built_in_tapered,
       "with this shape (two_wing is flat; the arms of \"arms\" have their own)"},
      {"boomerang.arm_length",
       [](const P& p) { return p.boomerang.planform == PlanformKind::kArms; },
       "with boomerang.shape = \"arms\" (each arm has its length)"},
      {"boomerang.arm_width",
       [](const P& p) { return p.boomerang.planform == PlanformKind::kArms; },
       "with boomerang.shape = \"arms\" (each arm has its chords)"},
      {"environment.wind_reference_height",
       [](const P& p) { return p.environment.wind_profile != WindProfile::kPowerLaw; },
       "unless environment.wind_profile = \"power_law\""},
      {"environment.wind_exponent",
       [](const P& p) { return p.environment.wind_profile != WindProfile::kPowerLaw; },
       "unless environment.wind_profile = \"power_law\""},
  };
  return keys;
}

// smaller < larger must hold between two numbers of the same unit once every key is known.
struct Ordering {
  std::string_view smaller;
  std::string_view larger;
};

const std::vector<Ordering>& Orderings() {
  static const std::vector<Ordering> orderings = {
      {"boomerang.arm_width", "boomerang.arm_length"},
      {"boomerang.tip_chord", "boomerang.arm_length"},
      {"boomerang.thickness", "boomerang.arm_width"},
  };
  return orderings;
}

std::string FullKey(const KeySpec& spec) {
  return spec.section.empty() ? std::string(spec.name)
                              : fmt::format("{}.{}", spec.section, spec.name);
}

std::optional<std::size_t> FindSpec(std::string_view full_key) {
  const std::vector<KeySpec>& schema = Schema();
  for (std::size_t i = 0; i < schema.size(); ++i) {
    if (FullKey(schema[i]) == full_key) {
      return i;
    }
  }
  return std::nullopt;
}

// A table path is a section if some key lives in it or below it (so a section holding only
// sub-sections, like [optimize] above [optimize.bounds], is still known).
bool IsSection(std::string_view path) {
  if (path.empty()) {
    return false;
  }
  for (const KeySpec& spec : Schema()) {
    if (spec.section == path) {
      return true;
    }
    if (spec.section.size() > path.size() && spec.section.starts_with(path) &&
        spec.section[path.size()] == '.') {
      return true;
    }
  }
  return false;
}

std::vector<std::string_view> SectionNames() {
  std::vector<std::string_view> names;
  for (const KeySpec& spec : Schema()) {
    if (!spec.section.empty() &&
        std::find(names.begin(), names.end(), spec.section) == names.end()) {
      names.push_back(spec.section);
    }
  }
  return names;
}

std::vector<std::string_view> KeyNames(std::string_view section) {
  std::vector<std::string_view> names;
  for (const KeySpec& spec : Schema()) {
    if (spec.section == section) {
      names.push_back(spec.name);
    }
  }
  return names;
}

std::string Join(const std::vector<std::string_view>& items, std::string_view quote = "") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) {
      out += ", ";
    }
    out += quote;
    out += items[i];
    out += quote;
  }
  return items.empty() ? std::string("(none)") : out;
}

std::string UnknownSectionMessage(std::string_view path) {
  const std::vector<std::string_view> sections = SectionNames();
  std::string message = fmt::format("unknown section [{}]; valid sections: {}",
                                    ShortenedForMessage(path), Join(sections));
  if (auto suggestion = Closest(path, sections)) {
    message += fmt::format("; did you mean [{}]?", *suggestion);
  }
  return message;
}

std::string UnknownKeyMessage(std::string_view section, std::string_view name) {
  const std::vector<std::string_view> keys = KeyNames(section);
  std::string message =
      section.empty()
          ? fmt::format("unknown top-level key '{}'; valid top-level keys: {}; sections: {}",
                        ShortenedForMessage(name), Join(keys), Join(SectionNames()))
          : fmt::format("unknown key '{}.{}' in [{}]; valid keys: {}", ShortenedForMessage(section),
                        ShortenedForMessage(name), ShortenedForMessage(section), Join(keys));
  if (auto suggestion = Closest(name, keys)) {
    return message + fmt::format("; did you mean '{}'?", *suggestion);
  }
  // The right key in the wrong section is a common slip, e.g. gravity under [throw].
  std::size_t best_distance = kMaxTypoDistance + 1;
  std::string best;
  for (const KeySpec& spec : Schema()) {
    if (spec.section == section) {
      continue;
    }
    if (best_distance == 0) break;  // The same name: nothing comes nearer.
    // Only a distance below the best so far matters; the band makes a huge name cheap.
    const std::size_t distance = BoundedEditDistance(name, spec.name, best_distance - 1);
    if (distance < best_distance) {
      best = FullKey(spec);
      best_distance = distance;
    }
  }
  if (!best.empty()) {
    message += fmt::format("; did you mean '{}'?", best);
  }
  return message;
}

std::string_view TypeName(toml::node_type type) {
  switch (type) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string RangeText(const Range& range, std::string_view unit) {
  std::string text = fmt::format("{}{}, {}{}", range.lo_open ? '(' : '[', range.lo, range.hi,
                                 range.hi_open ? ')' : ']');
  if (!unit.empty()) {
    text += fmt::format(" ({})", unit);
  }
  return text;
}

std::string VectorRangeText(const KeySpec& spec) {
  const auto same = [](const Range& a, const Range& b) {
    return a.lo == b.lo && a.hi == b.hi && a.lo_open == b.lo_open && a.hi_open == b.hi_open;
  };
  if (same(spec.ranges[0], spec.ranges[1]) && same(spec.ranges[0], spec.ranges[2])) {
    return "each in " + RangeText(spec.ranges[0], "");
  }
  std::string text;
  for (std::size_t i = 0; i < 3; ++i) {
    text += fmt::format("{}{} in {}", i > 0 ? ", " : "", spec.element_names[i],
                        RangeText(spec.ranges[i], ""));
  }
  return text;
}

std::string ChoicesText(const KeySpec& spec) { return Join(spec.choices, "\""); }

// Where a value came from. Messages are ordered by it so that the first error in the file is
// the one reported, then those of the overrides in the order given.
struct Location {
  int rank = 0;  // 0: the file; i + 1: the i-th override.
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::string label;  // "file:line" or "--set KEY=VALUE".
};

bool Before(const Location& a, const Location& b) {
  return std::tie(a.rank, a.line, a.column) < std::tie(b.rank, b.line, b.column);
}

struct Diagnostic {
  Location where;
  std::string message;
};

struct Given {
  Value value;
  Location where;
};

std::string Trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && is_space(text.front())) {
    text.remove_prefix(1);
  }
  while (!text.empty() && is_space(text.back())) {
    text.remove_suffix(1);
  }
  return std::string(text);
}

// What a shell user types for a string without quoting it twice: rk4, hess, two_wing.
bool IsBareWord(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == '+';
  });
}

std::string SyntaxErrorMessage(std::string_view source_name, const toml::parse_error& e) {
  // toml++ quotes the key it stumbled on, which may be as long as the file.
  std::string message =
      fmt::format("{}:{}:{}: {}", source_name, e.source().begin.line, e.source().begin.column,
                  ShortenedForMessage(e.description(), 4 * kMaxQuotedCharacters));
  // toml++ words a repeated key as a redefinition; say plainly what the user did.
  if (e.description().find("cannot redefine existing table") != std::string_view::npos) {
    message += " (repeated table: each table may be defined only once)";
  } else if (e.description().find("cannot redefine existing") != std::string_view::npos) {
    message += " (repeated key: each key may be given only once)";
  }
  return message;
}

// Reads a whole file of at most max_bytes; *error says "cannot read PATH: why" otherwise.
bool ReadSmallFile(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what,
                   std::string* text, std::string* error) {
  const std::string source_name = path.string();
  const auto cannot_read = [&](int error_number) {
    *error = fmt::format("cannot read {}: {}", source_name,
                         std::generic_category().message(error_number));
    return false;
  };
  // C stdio because it reliably sets errno, which gives the "No such file or directory" text.
  errno = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) {
    return cannot_read(errno);
  }
  // Read one byte past the limit to tell "exactly at the limit" from "over it" without stat,
  // which would not see through pipes.
  std::string buffer(max_bytes + 1, '\0');
  const std::size_t size = std::fread(buffer.data(), 1, buffer.size(), file.get());
  if (std::ferror(file.get())) {
    return cannot_read(errno);
  }
  if (size > max_bytes) {
    *error = fmt::format("cannot read {}: larger than the {} bytes ({} MiB) limit for {}",
                         source_name, max_bytes, static_cast<double>(max_bytes) / (1 << 20), what);
    return false;
  }
  buffer.resize(size);
  *text = std::move(buffer);
  return true;
}

class Reader {
 public:
  explicit Reader(std::string_view source_name)
      : source_name_(source_name), override_where_(Schema().size()), given_(Schema().size()) {}

  // Puts one --set into the file's table. Only structural mistakes (form, unknown key) fail
  // here; the value is checked with everything else by Validate.
  bool ApplyOverride(std::size_t index, const std::string& text, toml::table& root,
                     std::string* error) {
    // A mistyped override of a megabyte is quoted by its start (ShortenedForMessage).
    Location where{static_cast<int>(index) + 1, 0, 0, "--set " + ShortenedForMessage(text)};
    const auto fail = [&](const std::string& message) {
      *error = fmt::format("{}: {}", where.label, message);
      return false;
    };
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos) {
      return fail("missing '='; write KEY=VALUE, e.g. throw.speed=25");
    }
    const std::string key = Trim(std::string_view(text).substr(0, equals));
    const std::string value_text = Trim(std::string_view(text).substr(equals + 1));
    if (key.empty()) {
      return fail("empty key; write KEY=VALUE, e.g. throw.speed=25");
    }
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const std::size_t dot = key.find('.', start);
      parts.push_back(key.substr(start, dot == std::string::npos ? dot : dot - start));
      if (dot == std::string::npos) {
        break;
      }
      start = dot + 1;
    }
    if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
      return fail(fmt::format("malformed key '{}'; write section.key, e.g. throw.speed",
                              ShortenedForMessage(key)));
    }
    const std::size_t last_dot = key.rfind('.');
    const std::string section = last_dot == std::string::npos ? "" : key.substr(0, last_dot);
    const std::string name = parts.back();
    const std::optional<std::size_t> spec_index = FindSpec(key);
    if (!spec_index) {
      if (IsSection(key)) {
        return fail(
            fmt::format("[{}] is a section, not a key; write {}.KEY=VALUE with KEY one of {}", key,
                        key, Join(KeyNames(key))));
      }
      if (!section.empty() && !IsSection(section)) {
        return fail(UnknownSectionMessage(section));
      }
      return fail(UnknownKeyMessage(section, name));
    }
    if (value_text.empty()) {
      return fail(fmt::format("no value after '=' for {}", ShortenedForMessage(key)));
    }
    if (Schema()[*spec_index].kind == Kind::kArmList) {
      return fail(fmt::format("{} is a list of tables; write the arms in the file", key));
    }

    toml::table parsed;
    try {
      parsed = toml::parse(std::string_view("v = " + value_text), std::string_view(where.label));
    } catch (const toml::parse_error& e) {
      if (!IsBareWord(value_text)) {
        return fail(fmt::format("cannot parse '{}' as a TOML value: {}",
                                ShortenedForMessage(value_text),
                                ShortenedForMessage(e.description(), 4 * kMaxQuotedCharacters)));
      }
      parsed.insert_or_assign("v", value_text);
    }
    toml::node* value = parsed.get("v");
    if (parsed.size() != 1 || value == nullptr) {
      return fail(fmt::format("'{}' is not a single TOML value", ShortenedForMessage(value_text)));
    }

    toml::table* table = &root;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      toml::node* child = table->get(parts[i]);
      if (child == nullptr) {
        child = table->insert_or_assign(parts[i], toml::table{}).first->second.as_table();
      }
      if (!child->is_table()) {
        // The file's own mistake (throw = 5): report it where it is.
        const toml::source_region& source = child->source();
        std::string path = parts[0];
        for (std::size_t j = 1; j <= i; ++j) {
          path += "." + parts[j];
        }
        *error = fmt::format("{}:{}: {} must be a section (a table), not {}", source_name_,
                             source.begin.line, path, TypeName(child->type()));
        return false;
      }
      table = child->as_table();
    }
    table->insert_or_assign(name, std::move(*value));
    override_where_[*spec_index] = std::move(where);
    return true;
  }

  // Checks the merged table; returns the first problem, if any.
  std::optional<std::string> Validate(const toml::table& root) {
    Walk(root, "");
    if (!diagnostics_.empty()) {
      const auto first = std::min_element(
          diagnostics_.begin(), diagnostics_.end(),
          [](const Diagnostic& a, const Diagnostic& b) { return Before(a.where, b.where); });
      return fmt::format("{}: {}", first->where.label, first->message);
    }
    return CheckConflicts();
  }

  ProblemFile BuildProblemFile() const {
    const std::vector<KeySpec>& schema = Schema();
    ProblemFile file;
    for (std::size_t i = 0; i < schema.size(); ++i) {
      const Value* value = given_[i]
                               ? &given_[i]->value
                               : (schema[i].default_value ? &*schema[i].default_value : nullptr);
      if (value != nullptr && schema[i].set != nullptr) {
        schema[i].set(file, *value);
      }
    }
    file.problem.name = std::filesystem::path(source_name_).stem().string();
    // [family] has no tolerance or threads of its own: those of [optimize].
    file.family.tolerance = file.optimizer.tolerance;
    file.family.num_threads = file.optimizer.num_threads;
    return file;
  }

  // What needs several keys at once: the model against the planform, and the polar table, read
  // from its own file (relative to the problem file's directory).
  std::optional<std::string> CheckModelAndReadPolar(ProblemFile* file) const {
    Problem* problem = &file->problem;
    const BoomerangShape& shape = problem->boomerang;
    AerodynamicsConfig& aero = problem->aerodynamics;
    for (const IneffectiveKey& k : IneffectiveKeys()) {
      if (GivenFor(k.key) != nullptr && k.ineffective(*problem)) {
        return fmt::format("{}: {} has no effect {}; remove it", LabelOf(k.key), k.key, k.reason);
      }
    }
    if (GivenFor("boomerang.inertia_products") != nullptr &&
        GivenFor("boomerang.inertia_diagonal") == nullptr) {
      return fmt::format(
          "{}: boomerang.inertia_products needs boomerang.inertia_diagonal: a "
          "measured inertia is given whole",
          LabelOf("boomerang.inertia_products"));
    }
    if (std::string why; shape.inertia && !Planform::IsRigidBodyInertia(*shape.inertia, &why)) {
      // Blame where the moments were written (the file's line or the --set).
      return fmt::format("{}: boomerang.inertia_diagonal{}: {}",
                         LabelOf("boomerang.inertia_diagonal"),
                         GivenFor("boomerang.inertia_products") != nullptr
                             ? fmt::format(" with boomerang.inertia_products ({})",
                                           LabelOf("boomerang.inertia_products"))
                             : std::string(),
                         why);
    }
    const AirfoilPolarSpec& polar = aero.polar;
    if (!IsPaperModel(*problem) && polar.kind == PolarKind::kHess &&
        !(polar.stall_angle + polar.stall_blend < DegreesToRadians(90.0))) {
      return fmt::format(
          "{}: aerodynamics.polar_stall_deg + polar_stall_blend_deg = {} deg must "
          "stay below 90 deg (the attached polar must hand over before the flow "
          "turns edgewise)",
          LabelOf("aerodynamics.polar_stall_deg"),
          RadiansToDegrees(polar.stall_angle + polar.stall_blend));
    }
    if (aero.model == AerodynamicModel::kPaper && shape.planform != PlanformKind::kTwoWing) {
      return fmt::format(
          "{}: boomerang.shape = \"{}\" needs aerodynamics.model = \"blade_element\" or "
          "\"averaged\": the paper model (the default) describes the two-wing boomerang only",
          LabelOf("boomerang.shape"), ToString(shape.planform));
    }
    if (aero.model == AerodynamicModel::kPaper && shape.handedness == Handedness::kLeft) {
      return fmt::format(
          "{}: boomerang.handedness = \"left\" needs aerodynamics.model = \"blade_element\" or "
          "\"averaged\": the paper model is written for a right-handed boomerang",
          LabelOf("boomerang.handedness"));
    }
    if (shape.planform == PlanformKind::kArms && shape.arms.empty()) {
      return fmt::format(
          "{}: boomerang.shape = \"arms\" needs at least one [[boomerang.arms]] "
          "table",
          LabelOf("boomerang.shape"));
    }
    if (shape.planform != PlanformKind::kArms && !shape.arms.empty()) {
      return fmt::format("{}: [[boomerang.arms]] is read only with boomerang.shape = \"arms\"",
                         LabelOf("boomerang.arms"));
    }
    // The arms' own rules (overlaps among them) are the planform's; the file adds where they are.
    if (std::string why; shape.planform == PlanformKind::kArms && !Planform::IsValid(shape, &why)) {
      return fmt::format("{}: boomerang.arms: {}", LabelOf("boomerang.arms"), why);
    }
    if (file->optimizer.averaged_global_stage && aero.model != AerodynamicModel::kBladeElement) {
      return fmt::format(
          "{}: optimize.averaged_global_stage needs aerodynamics.model = "
          "\"blade_element\" (it flies the global stage with the averaged "
          "blade elements)",
          LabelOf("optimize.averaged_global_stage"));
    }
    const FamilyOptions& family = file->family;
    if (!(family.min_step <= family.initial_step && family.initial_step <= family.max_step)) {
      return fmt::format(
          "{}: the family's steps must satisfy family.min_step <= family.step <= "
          "family.max_step, not {:g} <= {:g} <= {:g}",
          LabelOf("family.step"), family.min_step, family.initial_step, family.max_step);
    }
    const bool table = aero.polar.kind == PolarKind::kTable;
    const std::string polar_file = aero.polar.table.source;
    if (table && polar_file.empty()) {
      return fmt::format(
          "{}: aerodynamics.polar = \"table\" needs aerodynamics.polar_file, the "
          "path of the table (alpha_deg, C_L, C_D[, C_M])",
          LabelOf("aerodynamics.polar"));
    }
    if (!table && !polar_file.empty()) {
      return fmt::format(
          "{}: aerodynamics.polar_file is read only with aerodynamics.polar = "
          "\"table\"",
          LabelOf("aerodynamics.polar_file"));
    }
    if (!table) return std::nullopt;
    std::filesystem::path path(polar_file);
    if (path.is_relative()) path = std::filesystem::path(source_name_).parent_path() / path;
    std::string text;
    std::string error;
    if (!ReadSmallFile(path, kMaxPolarTableBytes, "polar tables", &text, &error)) {
      return fmt::format("{}: aerodynamics.polar_file: {}", LabelOf("aerodynamics.polar_file"),
                         error);
    }
    if (!ParsePolarTable(text, path.string(), &aero.polar.table, &error)) return error;
    return std::nullopt;
  }

 private:
  Location FileLocation(const toml::source_region& source) const {
    return {0, source.begin.line, source.begin.column,
            fmt::format("{}:{}", source_name_, source.begin.line)};
  }

  void Report(Location where, std::string message) {
    diagnostics_.push_back({std::move(where), std::move(message)});
  }

  void Walk(const toml::table& table, const std::string& path) {
    for (auto&& [key, node] : table) {
      const std::string name(key.str());
      const std::string full = path.empty() ? name : fmt::format("{}.{}", path, name);
      if (const std::optional<std::size_t> index = FindSpec(full)) {
        Location where =
            override_where_[*index] ? *override_where_[*index] : FileLocation(node.source());
        if (std::optional<Value> value = Check(Schema()[*index], full, node, where)) {
          given_[*index] = Given{std::move(*value), std::move(where)};
        }
      } else if (IsSection(full)) {
        if (const toml::table* section = node.as_table()) {
          Walk(*section, full);
        } else {
          Report(FileLocation(key.source()),
                 fmt::format("{} must be a section (a table), not {}", ShortenedForMessage(full),
                             TypeName(node.type())));
        }
      } else if (node.is_table()) {
        // Also catches nesting deeper than the schema, e.g. [throw.extra].
        Report(FileLocation(key.source()), UnknownSectionMessage(full));
      } else {
        Report(FileLocation(key.source()), UnknownKeyMessage(path, name));
      }
    }
  }

  std::optional<double> ReadNumber(const toml::node& node, const std::string& key,
                                   const Range& range, std::string_view unit,
                                   const Location& where) {
    double number = 0.0;
    std::string written;
    if (const auto* integer = node.as_integer()) {
      number = static_cast<double>(integer->get());
      written = fmt::format("{}", integer->get());
    } else if (const auto* floating = node.as_floating_point()) {
      number = floating->get();
      written = fmt::format("{}", number);
    } else {
      Report(where, fmt::format("{} must be a number, not {}; valid range {}", key,
                                TypeName(node.type()), RangeText(range, unit)));
      return std::nullopt;
    }
    if (!std::isfinite(number)) {
      Report(where, fmt::format("{} = {} is not finite; valid range {}", key, written,
                                RangeText(range, unit)));
      return std::nullopt;
    }
    if (!range.Contains(number)) {
      Report(where, fmt::format("{} = {} is out of range: must be in {}", key, written,
                                RangeText(range, unit)));
      return std::nullopt;
    }
    return number;
  }

  std::optional<Value> Check(const KeySpec& spec, const std::string& key, const toml::node& node,
                             const Location& where) {
    Value value;
    switch (spec.kind) {
      case Kind::kNumber: {
        const std::optional<double> number =
            ReadNumber(node, key, spec.ranges[0], spec.unit, where);
        if (!number) {
          return std::nullopt;
        }
        value.number = *number;
        return value;
      }
      case Kind::kInteger: {
        const auto* integer = node.as_integer();
        if (integer == nullptr) {
          Report(where, fmt::format("{} must be an integer, not {}; valid range {}", key,
                                    TypeName(node.type()), RangeText(spec.ranges[0], spec.unit)));
          return std::nullopt;
        }
        if (!spec.ranges[0].ContainsInteger(integer->get())) {
          Report(where, fmt::format("{} = {} is out of range: must be in {}", key, integer->get(),
                                    RangeText(spec.ranges[0], spec.unit)));
          return std::nullopt;
        }
        value.integer = integer->get();
        return value;
      }
      case Kind::kBoolean: {
        const auto* boolean = node.as_boolean();
        if (boolean == nullptr) {
          Report(where, fmt::format("{} must be a boolean (true or false), not {}", key,
                                    TypeName(node.type())));
          return std::nullopt;
        }
        value.boolean = boolean->get();
        return value;
      }
      case Kind::kChoice:
      case Kind::kText: {
        const auto* string = node.as_string();
        if (string == nullptr) {
          Report(where, spec.kind == Kind::kText
                            ? fmt::format("{} must be a string, not {}", key, TypeName(node.type()))
                            : fmt::format("{} must be a string, not {}; valid values: {}", key,
                                          TypeName(node.type()), ChoicesText(spec)));
          return std::nullopt;
        }
        value.text = string->get();
        if (spec.kind == Kind::kChoice &&
            std::find(spec.choices.begin(), spec.choices.end(), value.text) == spec.choices.end()) {
          std::string message = fmt::format("{} = \"{}\" is not valid: must be one of {}", key,
                                            ShortenedForMessage(value.text), ChoicesText(spec));
          if (auto suggestion = Closest(value.text, spec.choices)) {
            message += fmt::format("; did you mean \"{}\"?", *suggestion);
          }
          Report(where, std::move(message));
          return std::nullopt;
        }
        return value;
      }
      case Kind::kVector3: {
        const std::string shape =
            fmt::format("{} must be an array of 3 numbers [{}]", key, spec.unit);
        const toml::array* array = node.as_array();
        if (array == nullptr) {
          Report(where, fmt::format("{}, not {}; {}", shape, TypeName(node.type()),
                                    VectorRangeText(spec)));
          return std::nullopt;
        }
        if (array->size() != 3) {
          Report(where, fmt::format("{}, got {}; {}", shape, array->size(), VectorRangeText(spec)));
          return std::nullopt;
        }
        bool ok = true;
        for (std::size_t i = 0; i < 3; ++i) {
          const toml::node& element = *array->get(i);
          // A multi-line array in a file points at the element's own line.
          const Location element_where = where.rank == 0 ? FileLocation(element.source()) : where;
          const std::optional<double> number = ReadNumber(element, fmt::format("{}[{}]", key, i),
                                                          spec.ranges[i], spec.unit, element_where);
          if (number) {
            value.vector[static_cast<Eigen::Index>(i)] = *number;
          } else {
            ok = false;
          }
        }
        if (!ok) {
          return std::nullopt;
        }
        return value;
      }
      case Kind::kArmList: {
        const toml::array* array = node.as_array();
        if (array == nullptr || !array->is_array_of_tables() || array->empty()) {
          Report(where, fmt::format("{} must be an array of tables, one [[{}]] per arm, each with "
                                    "the keys {}",
                                    key, key, ArmKeyNames()));
          return std::nullopt;
        }
        bool ok = true;
        for (std::size_t i = 0; i < array->size(); ++i) {
          const toml::table& arm_table = *array->get(i)->as_table();
          const Location arm_where = where.rank == 0 ? FileLocation(arm_table.source()) : where;
          std::optional<ArmSpec> arm =
              CheckArm(arm_table, fmt::format("{}[{}]", key, i + 1), arm_where);
          if (arm) {
            value.arms.push_back(*arm);
          } else {
            ok = false;
          }
        }
        if (!ok) return std::nullopt;
        return value;
      }
      case Kind::kInterval: {
        const std::string shape =
            fmt::format("{} must be an array [lower, upper] of 2 numbers{}", key,
                        spec.unit.empty() ? "" : fmt::format(" ({})", spec.unit));
        const toml::array* array = node.as_array();
        if (array == nullptr || array->size() != 2) {
          Report(where, fmt::format("{}, {}; each in {}", shape,
                                    array == nullptr ? fmt::format("not {}", TypeName(node.type()))
                                                     : fmt::format("got {}", array->size()),
                                    RangeText(spec.ranges[0], spec.unit)));
          return std::nullopt;
        }
        double ends[2];
        for (std::size_t i = 0; i < 2; ++i) {
          const toml::node& element = *array->get(i);
          const Location element_where = where.rank == 0 ? FileLocation(element.source()) : where;
          const std::optional<double> number = ReadNumber(element, fmt::format("{}[{}]", key, i),
                                                          spec.ranges[0], spec.unit, element_where);
          if (!number) return std::nullopt;
          ends[i] = *number;
        }
        if (!(ends[0] < ends[1])) {
          Report(where, fmt::format("{} = [{}, {}] must have lower < upper (to keep a parameter "
                                    "fixed, leave it out of [optimize.bounds])",
                                    key, ends[0], ends[1]));
          return std::nullopt;
        }
        value.vector = Eigen::Vector3d(ends[0], ends[1], 0.0);
        return value;
      }
    }
    return std::nullopt;
  }

  static std::string ArmKeyNames() {
    std::vector<std::string_view> names;
    for (const ArmKey& arm_key : ArmKeys()) names.push_back(arm_key.name);
    return Join(names);
  }

  // One [[boomerang.arms]] table: every key known, in range; length and root_chord given.
  std::optional<ArmSpec> CheckArm(const toml::table& table, const std::string& label,
                                  const Location& where) {
    ArmSpec arm;
    bool ok = true;
    std::vector<std::string_view> names;
    for (const ArmKey& arm_key : ArmKeys()) names.push_back(arm_key.name);
    for (auto&& [name, node] : table) {
      if (std::find(names.begin(), names.end(), name.str()) == names.end()) {
        std::string message = fmt::format("unknown key '{}' in {}; valid keys: {}",
                                          ShortenedForMessage(name.str()), label, Join(names));
        if (auto suggestion = Closest(name.str(), names)) {
          message += fmt::format("; did you mean '{}'?", *suggestion);
        }
        Report(where.rank == 0 ? FileLocation(name.source()) : where, std::move(message));
        ok = false;
      }
    }
    for (const ArmKey& arm_key : ArmKeys()) {
      const toml::node* node = table.get(arm_key.name);
      if (node == nullptr) {
        if (arm_key.default_value) {
          arm_key.set(arm, *arm_key.default_value);
        } else if (arm_key.name != "tip_chord" && ok) {
          // tip_chord defaults to root_chord. A missing key is reported only when no key was
          // unknown: a misspelt root_chord should be named as a typo, not as missing.
          Report(where, fmt::format("{} needs {} [{}]", label, arm_key.name, arm_key.unit));
          ok = false;
        }
        continue;
      }
      const Location key_where = where.rank == 0 ? FileLocation(node->source()) : where;
      const std::optional<double> number = ReadNumber(
          *node, fmt::format("{}.{}", label, arm_key.name), arm_key.range, arm_key.unit, key_where);
      if (number) {
        arm_key.set(arm, *number);
      } else {
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    // A chord as long as the arm is a plate, not an arm: the strip model needs length >> chord.
    for (const auto& [name, chord] :
         {std::pair<std::string_view, double>{"root_chord", arm.root_chord},
          std::pair<std::string_view, double>{"tip_chord", arm.tip_chord}}) {
      if (chord < arm.length) continue;
      // Both chords are given here: a defaulted tip_chord equals root_chord, checked first.
      const toml::node* node = table.get(name);
      Report(where.rank == 0 && node != nullptr ? FileLocation(node->source()) : where,
             fmt::format("{}.{} = {} m must be less than the arm's length = {} m", label, name,
                         chord, arm.length));
      return std::nullopt;
    }
    return arm;
  }

  // Where a key was given ("file:line" or "--set ..."), or the file's name if it was not.
  std::string LabelOf(std::string_view full_key) const {
    const Given* given = GivenFor(full_key);
    return given ? given->where.label : source_name_;
  }

  const Given* GivenFor(std::string_view full_key) const {
    const std::optional<std::size_t> index = FindSpec(full_key);
    return index && given_[*index] ? &*given_[*index] : nullptr;
  }

  std::optional<std::string> CheckConflicts() const {
    for (const Conflict& conflict : Conflicts()) {
      const Given* key = GivenFor(conflict.key);
      if (key == nullptr) {
        continue;
      }
      for (std::string_view other_key : conflict.others) {
        if (const Given* other = GivenFor(other_key)) {
          return fmt::format("{}: {} conflicts with {} ({}): {}", key->where.label, conflict.key,
                             other_key, other->where.label, conflict.reason);
        }
      }
    }
    return std::nullopt;
  }

 public:
  // On the built problem, so that an ordering with a key the problem does not use is skipped:
  // the default thickness cannot forbid a blade-element boomerang a 3 mm chord.
  std::optional<std::string> CheckOrderings(const Problem& problem) const {
    const auto ineffective = [&](std::string_view key) {
      for (const IneffectiveKey& k : IneffectiveKeys()) {
        if (k.key == key && k.ineffective(problem)) return true;
      }
      return false;
    };
    for (const Ordering& ordering : Orderings()) {
      if (ineffective(ordering.smaller) || ineffective(ordering.larger)) continue;
      const KeySpec& smaller_spec = Schema()[*FindSpec(ordering.smaller)];
      const KeySpec& larger_spec = Schema()[*FindSpec(ordering.larger)];
      const Given* smaller = GivenFor(ordering.smaller);
      const Given* larger = GivenFor(ordering.larger);
      // An optional key (no default) that was not given has nothing to compare.
      if ((smaller == nullptr && !smaller_spec.default_value) ||
          (larger == nullptr && !larger_spec.default_value)) {
        continue;
      }
      const double smaller_value =
          smaller ? smaller->value.number : smaller_spec.default_value->number;
      const double larger_value = larger ? larger->value.number : larger_spec.default_value->number;
      if (smaller_value < larger_value) {
        continue;
      }
      // Point at a key the user wrote (defaults are consistent), and say where the other is from.
      const bool at_smaller = smaller != nullptr;
      const std::string_view other_key = at_smaller ? ordering.larger : ordering.smaller;
      const Given* other = at_smaller ? larger : smaller;
      const std::string label = at_smaller ? smaller->where.label
                                : larger   ? larger->where.label
                                           : std::string(source_name_);
      return fmt::format("{}: {} = {} {} must be less than {} = {} {} ({} {})", label,
                         ordering.smaller, smaller_value, smaller_spec.unit, ordering.larger,
                         larger_value, larger_spec.unit, other_key,
                         other ? "at " + other->where.label : std::string("by default"));
    }
    return std::nullopt;
  }

 private:
  std::string source_name_;
  std::vector<std::optional<Location>> override_where_;  // Per schema key: the --set that set it.
  std::vector<std::optional<Given>> given_;              // Per schema key: its checked value.
  std::vector<Diagnostic> diagnostics_;
};

bool Parse(std::string_view toml_text, std::string_view source_name,
           const std::vector<std::string>& overrides, ProblemFile* file, std::string* error) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    *error = SyntaxErrorMessage(source_name, e);
    return false;
  }
  Reader reader(source_name);
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    if (!reader.ApplyOverride(i, overrides[i], root, error)) {
      return false;
    }
  }
  if (std::optional<std::string> message = reader.Validate(root)) {
    *error = std::move(*message);
    return false;
  }
  ProblemFile built = reader.BuildProblemFile();
  if (std::optional<std::string> message = reader.CheckModelAndReadPolar(&built)) {
    *error = std::move(*message);
    return false;
  }
  if (std::optional<std::string> message = reader.CheckOrderings(built.problem)) {
    *error = std::move(*message);
    return false;
  }
  built.text = std::string(toml_text);
  *file = std::move(built);
  return true;
}

}  // namespace

bool ParseProblemText(std::string_view toml_text, std::string_view source_name,
                      const std::vector<std::string>& overrides, ProblemFile* file,
                      std::string* error) {
  // Bad input is reported, not thrown; only resource exhaustion can land here.
  try {
    return Parse(toml_text, source_name, overrides, file, error);
  } catch (const std::exception& e) {
    *error = fmt::format("{}: {}", source_name, e.what());
    return false;
  }
}

bool LoadProblemFile(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                     ProblemFile* file, std::string* error) {
  std::string text;
  if (!ReadSmallFile(path, kMaxProblemFileBytes, "problem files", &text, error)) return false;
  return ParseProblemText(text, path.string(), overrides, file, error);
}

}  // namespace boomerang
