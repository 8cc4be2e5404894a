// Progress on stderr for work that takes more than a moment (optimize, simulate, dispersion):
// nothing during the first second, so quick work stays silent; then on a terminal one line,
// rewritten ten times a second, and into a file or a pipe a line a second, so that logs stay
// readable; nothing at all with --quiet.
#ifndef BOOMERANG_CLI_PROGRESS_LINE_H_
#define BOOMERANG_CLI_PROGRESS_LINE_H_

#include <functional>
#include <ostream>
#include <string>

#include "boomerang/core/clock.h"

namespace boomerang::cli {

class ProgressLine {
 public:
  // `terminal`: whether `out` is a terminal (rewritten line) or a file or pipe (a line each).
  ProgressLine(bool quiet, bool terminal, std::ostream& out, const Clock& clock = SteadyClock());
  // The settings for stderr: terminal when it is one.
  static ProgressLine ForStderr(bool quiet);

  // Shows text() when a line is due; text is only built then. Not thread-safe: callers
  // serialise (the library's progress callbacks are never concurrent).
  void Update(const std::function<std::string()>& text);
  // Ends a rewritten line, so that what follows starts on its own.
  void Finish();

  static constexpr double kQuietPeriod = 1.0;       // [s] before the first line
  static constexpr double kTerminalInterval = 0.1;  // [s]
  static constexpr double kLogInterval = 1.0;       // [s]

 private:
  bool quiet_;
  bool terminal_;
  std::ostream* out_;
  const Clock* clock_;
  double start_s_;
  double last_s_;
  bool line_open_ = false;
};

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_PROGRESS_LINE_H_
