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
#include "boomerang/io/toml_walker.h"

namespace boomerang {
namespace {

using internal::CheckConflicts;
using internal::CheckModelRules;
using internal::CheckOrderings;
using internal::SyntaxErrorMessage;
using internal::TomlWalker;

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
