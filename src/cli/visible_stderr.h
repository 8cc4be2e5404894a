// std::cerr for people: every message the command line writes there, whatever it quotes (a
// key, a value, a path, CLI11's words), shows control characters instead of sending them to the
// terminal (boomerang/core/visible_text.h). The progress line, whose carriage return and
// clear-to-end-of-line are meant, writes through RawStderr() instead.
#ifndef BOOMERANG_CLI_VISIBLE_STDERR_H_
#define BOOMERANG_CLI_VISIBLE_STDERR_H_

#include <ostream>

namespace boomerang::cli {

// Once, from main(), before anything is written to std::cerr.
void ShowControlCharactersOnStderr();

// stderr as it is, for text whose control characters are the command line's own.
std::ostream& RawStderr();

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_VISIBLE_STDERR_H_
