// Reading a problem file: the size limit, opening and reading it, the TOML parse, and the steps
// of the reader in order: the overrides and each key on its own (toml_walker.h), the rules
// between keys (problem_rules.h), the polar table's own file, the orderings.
#include "boomerang/io/problem_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cerrno>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

#include "boomerang/aero/airfoil_polar.h"
#include "boomerang/io/problem_messages.h"
#include "boomerang/io/problem_rules.h"
#include "boomerang/io/small_file.h"
#include "boomerang/io/toml_walker.h"

namespace boomerang {
namespace {

using internal::CheckConflicts;
using internal::CheckModelRules;
using internal::CheckOrderings;
using internal::ReadSmallFile;
using internal::SyntaxErrorMessage;
using internal::TomlWalker;

// aerodynamics.polar = "table": the table, read from its own file (relative to the problem
// file's directory); CheckModelRules has made sure that polar_file is given with it and only then.
std::optional<std::string> ReadPolarTable(const TomlWalker& given, Problem* problem) {
  AerodynamicsConfig& aero = problem->aerodynamics;
  const bool table = aero.polar.kind == PolarKind::kTable;
  const std::string polar_file = aero.polar.table.source;
  if (!table) return std::nullopt;
  std::filesystem::path path(polar_file);
  if (path.is_relative()) path = std::filesystem::path(given.source_name()).parent_path() / path;
  std::string text;
  std::string error;
  if (!ReadSmallFile(path, kMaxPolarTableBytes, "polar tables", &text, &error)) {
    return fmt::format("{}: aerodynamics.polar_file: {}", given.LabelOf("aerodynamics.polar_file"),
                       error);
  }
  if (!ParsePolarTable(text, path.string(), &aero.polar.table, &error)) return error;
  return std::nullopt;
}

// [fit] observed: each path resolved against the problem file's directory, as the polar table's;
// read by `boomerang fit` only (fit/fit_problem.h), so that no other command needs the tracks.
void ResolveObservedPaths(const TomlWalker& given, FitSpec* fit) {
  fit->observed.clear();
  for (const std::string& written : fit->observed_as_written) {
    std::filesystem::path path(written);
    if (path.is_relative()) path = std::filesystem::path(given.source_name()).parent_path() / path;
    fit->observed.push_back(path);
  }
  fit->observed_where = given.LabelOf("fit.observed");
}

bool Parse(std::string_view toml_text, std::string_view source_name,
           const std::vector<std::string>& overrides, ProblemFile* file, std::string* error) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    *error = SyntaxErrorMessage(source_name, e);
    return false;
  }
  TomlWalker walker(source_name);
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    if (!walker.ApplyOverride(i, overrides[i], root, error)) {
      return false;
    }
  }
  if (std::optional<std::string> message = walker.Validate(root)) {
    *error = std::move(*message);
    return false;
  }
  if (std::optional<std::string> message = CheckConflicts(walker)) {
    *error = std::move(*message);
    return false;
  }
  ProblemFile built = walker.BuildProblemFile();
  ResolveObservedPaths(walker, &built.fit);
  if (std::optional<std::string> message = CheckModelRules(walker, built)) {
    *error = std::move(*message);
    return false;
  }
  if (std::optional<std::string> message = ReadPolarTable(walker, &built.problem)) {
    *error = std::move(*message);
    return false;
  }
  if (std::optional<std::string> message = CheckOrderings(walker, built.problem)) {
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
