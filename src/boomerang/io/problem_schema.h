// The problem file's key schema (docs/problem-files.md): one entry per key a file may contain,
// with its kind, unit, range, default and the setter that converts it into the ProblemFile; the
// numbers of a Problem are the key registry's rows (problem_key_registry.h), which give them.
// Sections, "valid keys" lists, defaults and --set all follow from this one table.
// Internal to the reader.
#ifndef BOOMERANG_IO_PROBLEM_SCHEMA_H_
#define BOOMERANG_IO_PROBLEM_SCHEMA_H_

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/io/problem_file.h"
#include "boomerang/model/problem.h"
#include "boomerang/model/problem_key_registry.h"
#include "boomerang/model/value_range.h"

namespace boomerang::internal {

enum class Kind {
  kNumber,    // A float or an integer (never a boolean), finite, in range.
  kInteger,   // An integer only: a count, where 2.5 would be a mistake rather than a value.
  kChoice,    // One of a fixed list of strings.
  kText,      // Any string.
  kVector3,   // An array of exactly three numbers, each with its own range.
  kInterval,  // An array [lower, upper] of two numbers in one range, with lower < upper.
  kArmList,   // An array of tables ([[boomerang.arms]]), each checked against ArmKeys().
  kBoolean,   // true or false (never 0 or 1).
  kTextList,  // A string, or an array of one or more strings ([fit] observed).
  // A table of quoted dotted keys of the key registry, each an interval [lower, upper] in its
  // row's unit and range ([fit.bounds]).
  kKeyedIntervals,
};

// One entry of a kKeyedIntervals table, as written (in the row's file unit).
struct KeyedInterval {
  std::string key;
  double lower = 0.0;
  double upper = 0.0;
  std::string where;  // "file:line" or "--set ..."
};

// A key's value as written, in file units; the setter converts.
struct Value {
  double number = 0.0;
  std::int64_t integer = 0;
  bool boolean = false;
  std::string text;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  std::vector<ArmSpec> arms;
  std::vector<std::string> texts;              // kTextList
  std::vector<KeyedInterval> keyed_intervals;  // kKeyedIntervals
};

using Setter = std::function<void(ProblemFile&, const Value&)>;

struct KeySpec {
  std::string_view section;  // Dotted table path ("throw", "optimize.bounds"); "" = top level.
  std::string_view name;
  Kind kind = Kind::kNumber;
  std::string_view unit;               // As written in the file; "" when dimensionless.
  std::array<ValueRange, 3> ranges{};  // [0] for a scalar; one per vector element.
  std::array<std::string_view, 3> element_names{};  // kVector3 only, for messages.
  std::vector<std::string_view> choices;            // kChoice only.
  std::optional<Value> default_value;  // nullopt: optional, the Problem field stays unset.
  Setter set = nullptr;                // nullptr: accepted and ignored.
  // A number of a Problem (or its bounds, in [optimize.bounds]): the key registry's row, whose
  // unit, range and default these are and which converts the value to SI and sets it.
  const ProblemKey* problem_key = nullptr;
};

// [[boomerang.arms]]: the keys of one arm's table, with its own defaults; length and root_chord
// must be given.
struct ArmKey {
  std::string_view name;
  std::string_view unit;
  ValueRange range;
  std::optional<double> default_value;  // nullopt: required
  void (*set)(ArmSpec&, double);
};
const std::vector<ArmKey>& ArmKeys();

// Every key, in the order the documentation and the messages list them.
const std::vector<KeySpec>& Schema();

// "section.name", or "name" at the top level.
std::string FullKey(const KeySpec& spec);
// The index in Schema() of a dotted key, if it is one.
std::optional<std::size_t> FindSpec(std::string_view full_key);
// A table path is a section if some key lives in it or below it (so a section holding only
// sub-sections, like [optimize] above [optimize.bounds], is still known).
bool IsSection(std::string_view path);
std::vector<std::string_view> SectionNames();                      // in schema order, each once
std::vector<std::string_view> KeyNames(std::string_view section);  // of that section alone

}  // namespace boomerang::internal

#endif  // BOOMERANG_IO_PROBLEM_SCHEMA_H_
