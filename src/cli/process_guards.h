// What the command line does to its own process before any work, so that a limit or a closed
// descriptor the user's shell set up ends in a message instead of a silent death or a lost
// answer (docs/reliability.md, "Limits of the process"):
// - a closed stdin, stdout or stderr is held by /dev/null opened read-only, so that no file the
//   command opens later takes its number (the answer would go into a CSV), and a write to it
//   fails (EBADF) where it can be reported;
// - SIGPIPE and SIGXFSZ are ignored: a reader that leaves early or `ulimit -f` then fail the write
//   with EPIPE or EFBIG, which the output code reports with the option and the path (and the
//   temporary file is removed) instead of killing the process mid-write;
// - stdout's fate is checked: CheckStandardOutput flushes it and says once why it failed.
#ifndef BOOMERANG_CLI_PROCESS_GUARDS_H_
#define BOOMERANG_CLI_PROCESS_GUARDS_H_

namespace boomerang::cli {

// Once, first thing in main() (before anything opens a file).
void GuardStandardDescriptorsAndSignals();

// Flushes std::cout and stdout. False when anything written to stdout so far did not reach it
// (a full disk, a closed stdout, a pipe whose reader left); the first such failure prints
// "boomerang: cannot write to stdout: <the system's words>" on stderr, later calls print nothing.
// A command that gets false exits with status 2: its answer is lost.
bool CheckStandardOutput();

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_PROCESS_GUARDS_H_
