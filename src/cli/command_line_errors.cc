#include "cli/command_line_errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "boomerang/core/spelling_suggestion.h"

namespace boomerang::cli {

using internal::Closest;
using internal::ShortenedForMessage;

std::optional<std::string> UnknownCommandMessage(std::string_view word,
                                                 const std::vector<std::string_view>& commands) {
  if (word == "-h" || word == "--help" || word == "--version") return std::nullopt;
  if (!word.empty() && word.front() == '-') {
    return fmt::format(
        "unknown option '{}' before the command; the options follow it: boomerang "
        "{} FILE [OPTIONS]",
        ShortenedForMessage(word), fmt::join(commands, "|"));
  }
  if (std::find(commands.begin(), commands.end(), word) != commands.end()) return std::nullopt;
  std::string message = fmt::format("unknown command '{}'; the commands are {}",
                                    ShortenedForMessage(word), fmt::join(commands, ", "));
  if (const auto nearest = Closest(word, commands)) {
    message += fmt::format("; did you mean '{}'?", *nearest);
  }
  return message;
}

std::string UnplacedArgumentsMessage(const CLI::App& command) {
  std::vector<std::string> names;  // Every long option of the command, with its dashes.
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  }
  const std::vector<std::string_view> candidates(names.begin(), names.end());
  std::string message;
  bool after_unknown_option = false;  // "--plto x.svg": x.svg is the unknown option's value
  for (const std::string& argument : command.remaining()) {
    const bool is_option = argument.size() > 1 && argument.front() == '-';
    if (!is_option && after_unknown_option) {
      after_unknown_option = false;
      continue;
    }
    after_unknown_option = is_option && argument.find('=') == std::string::npos;
    if (!message.empty()) message += "; ";
    if (is_option) {
      const std::string option = argument.substr(0, argument.find('='));
      message += fmt::format("unknown option '{}'", ShortenedForMessage(option));
      if (const auto nearest = Closest(option, candidates)) {
        message += fmt::format("; did you mean '{}'?", *nearest);
      }
    } else {
      message += fmt::format("unexpected argument '{}'", ShortenedForMessage(argument));
    }
  }
  return message;
}

namespace {

// The number a whole option value spells, or nullopt ("", "1.5x", "nan", "inf").
std::optional<double> ParseFiniteNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

CLI::Validator NumberIn(double lo, double hi, std::string_view unit) {
  const std::string range = fmt::format("[{}, {}]{}{}", lo, hi, unit.empty() ? "" : " ", unit);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::optional<double> value = ParseFiniteNumber(text);
        if (value && *value >= lo && *value <= hi) return "";
        return fmt::format("must be a number in {}, not '{}'", range, ShortenedForMessage(text));
      },
      "NUMBER in " + range);
}

CLI::Validator WholeNumberIn(long long lo, long long hi) {
  const std::string range = fmt::format("[{}, {}]", lo, hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        // Parsed as an integer, not a double: 2^53 + 1 would round onto 2^53 and pass.
        errno = 0;
        char* end = nullptr;
        const long long value = std::strtoll(text.c_str(), &end, 10);
        const bool whole = !text.empty() && end == text.c_str() + text.size() && errno != ERANGE &&
                           text.find_first_of(" \t") == std::string::npos;
        if (whole && value >= lo && value <= hi) return "";
        return fmt::format("must be a whole number in {}, not '{}'", range,
                           ShortenedForMessage(text));
      },
      "INTEGER in " + range);
}

CLI::Validator NonEmptyPath() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (!text.empty()) return "";
        return "is an empty path (an unset shell variable?); give a file name, or - for stdout";
      },
      "PATH");
}

}  // namespace boomerang::cli
