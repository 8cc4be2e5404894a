// The TOML walker of the problem-file reader: puts the --set overrides into the parsed table,
// walks the table against the key schema (problem_schema.h), checks each key's type, unit and
// range, keeps where every value came from (file:line or --set), and builds the ProblemFile from
// the checked values and the schema's defaults. The rules between keys are problem_rules.h's.
// Internal to the reader.
#ifndef BOOMERANG_IO_TOML_WALKER_H_
#define BOOMERANG_IO_TOML_WALKER_H_

#include <toml++/toml.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "boomerang/io/problem_file.h"
#include "boomerang/io/problem_schema.h"
#include "boomerang/model/problem.h"

namespace boomerang::internal {

// Where a value came from. Messages are ordered by it so that the first error in the file is
// the one reported, then those of the overrides in the order given.
struct Location {
  int rank = 0;  // 0: the file; i + 1: the i-th override.
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::string label;  // "file:line" or "--set KEY=VALUE".
};

// a comes first in the messages' order.
bool Before(const Location& a, const Location& b);

// One key's own problem; the first in Location order is the one reported.
struct Diagnostic {
  Location where;
  std::string message;
};

// A key's checked value, in file units, and where it was given.
struct Given {
  Value value;
  Location where;
};

class TomlWalker {
 public:
  explicit TomlWalker(std::string_view source_name);

  // Puts one --set into the file's table. Only structural mistakes (form, unknown key) fail
  // here; the value is checked with everything else by Validate.
  bool ApplyOverride(std::size_t index, const std::string& text, toml::table& root,
                     std::string* error);

  // Checks every key of the merged table on its own (type, unit, range; unknown sections and
  // keys); returns the first problem in file order, then in the order of the overrides.
  std::optional<std::string> Validate(const toml::table& root);

  // The checked values, and the schema's defaults for the keys not given; the name is the
  // source's stem; [family] takes optimize.tolerance and num_threads.
  ProblemFile BuildProblemFile() const;

  // Where a key was given ("file:line" or "--set ..."), or the file's name if it was not.
  std::string LabelOf(std::string_view full_key) const;

  // The checked value of a key and where it was given; null when it was not.
  const Given* GivenFor(std::string_view full_key) const;

  const std::string& source_name() const { return source_name_; }

 private:
  Location FileLocation(const toml::source_region& source) const;

  void Report(Location where, std::string message);

  void Walk(const toml::table& table, const std::string& path);

  std::optional<double> ReadNumber(const toml::node& node, const std::string& key,
                                   const ValueRange& range, std::string_view unit,
                                   const Location& where);

  // An array [lower, upper] of two numbers in range, lower < upper.
  std::optional<std::pair<double, double>> ReadInterval(const toml::node& node,
                                                        const std::string& key,
                                                        const ValueRange& range,
                                                        std::string_view unit,
                                                        const Location& where);

  std::optional<Value> Check(const KeySpec& spec, const std::string& key, const toml::node& node,
                             const Location& where);

  static std::string ArmKeyNames();

  // One [[boomerang.arms]] table: every key known, in range; length and root_chord given.
  std::optional<ArmSpec> CheckArm(const toml::table& table, const std::string& label,
                                  const Location& where);

  std::string source_name_;
  std::vector<std::optional<Location>> override_where_;  // Per schema key: the --set that set it.
  std::vector<std::optional<Given>> given_;              // Per schema key: its checked value.
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace boomerang::internal

#endif  // BOOMERANG_IO_TOML_WALKER_H_
