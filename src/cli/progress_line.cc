#include "cli/progress_line.h"

#include <unistd.h>

#include <iostream>
#include <limits>

#include "boomerang/core/visible_text.h"
#include "cli/visible_stderr.h"

namespace boomerang::cli {

ProgressLine::ProgressLine(bool quiet, bool terminal, std::ostream& out, const Clock& clock)
    : quiet_(quiet),
      terminal_(terminal),
      out_(&out),
      clock_(&clock),
      start_s_(clock.Seconds()),
      last_s_(-std::numeric_limits<double>::infinity()) {}

ProgressLine ProgressLine::ForStderr(bool quiet) {
  // Its \r and clear-to-end are meant; the text between them is shown visible below.
  return ProgressLine(quiet, ::isatty(STDERR_FILENO) != 0, RawStderr());
}

void ProgressLine::Update(const std::function<std::string()>& text) {
  if (quiet_) return;
  const double now = clock_->Seconds();
  if (now - start_s_ < kQuietPeriod) return;
  if (now - last_s_ < (terminal_ ? kTerminalInterval : kLogInterval)) return;
  last_s_ = now;
  if (terminal_) {
    // \r and clear to the end of the line: a shorter line leaves nothing of a longer one.
    *out_ << '\r' << internal::WithControlCharactersShown(text()) << "\x1b[K" << std::flush;
    line_open_ = true;
  } else {
    *out_ << internal::WithControlCharactersShown(text()) << '\n' << std::flush;
  }
}

void ProgressLine::Finish() {
  if (line_open_) *out_ << '\n' << std::flush;
  line_open_ = false;
}

}  // namespace boomerang::cli
