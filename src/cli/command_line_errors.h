// Messages for a mistyped command line: an unknown command or option gets the nearest valid
// one, and a bad option value names the option, what it must be and what was given.
#ifndef BOOMERANG_CLI_COMMAND_LINE_ERRORS_H_
#define BOOMERANG_CLI_COMMAND_LINE_ERRORS_H_

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace boomerang::cli {

// "unknown command 'simulat'; the commands are ...; did you mean 'simulate'?" for the first
// word of the command line, or a message for an option given before the command; nullopt when
// `word` is a command, --help, -h or --version.
std::optional<std::string> UnknownCommandMessage(std::string_view word,
                                                 const std::vector<std::string_view>& commands);

// For each argument of `command` that CLI11 could not place: "unknown option '--plto'; did you
// mean '--plot'?", or "unexpected argument 'x'". Empty when there is none.
std::string UnplacedArgumentsMessage(const CLI::App& command);

// A validator for a number option: accepts a finite number in [lo, hi] and otherwise says
// "must be a number in [lo, hi] UNIT, not 'abc'" (CLI11 puts the option's name in front).
CLI::Validator NumberIn(double lo, double hi, std::string_view unit);
// The same for a whole number in [lo, hi].
CLI::Validator WholeNumberIn(long long lo, long long hi);
// A validator for an output path: an empty one (an unset shell variable, `--csv "$OUT"`) is
// refused with what to give instead, rather than taken for "no output asked for".
CLI::Validator NonEmptyPath();

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_COMMAND_LINE_ERRORS_H_
