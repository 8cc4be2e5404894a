// Ctrl-C, kill, a closed terminal and the soft CPU-time limit (SIGINT, SIGTERM, SIGHUP, SIGXCPU),
// for the command line. The first such signal only raises a flag: the search, the flights and the
// blocked writes look at it, stop cleanly and the command prints what it has. A second one means
// "now" (but a repeat of SIGXCPU, which the kernel sends every second past the soft limit): the
// emergency cleanup runs at once inside the handler (the temporary file of a write in progress,
// the gnuplot child and its temporary directory) and the process dies by that signal.
//
// Work that starts after the first signal (printing the answer, writing the files asked for), and
// the write of a finished file, runs to its end: only the work in progress when it came is cut
// short, and a second signal ends the rest.
#ifndef BOOMERANG_CLI_INTERRUPT_H_
#define BOOMERANG_CLI_INTERRUPT_H_

#include <signal.h>

#include <atomic>

namespace boomerang::cli {

// Installs the handlers (sigaction, without SA_RESTART, so that a blocking write or open returns
// EINTR and can be abandoned) for the signals not ignored at that moment (nohup keeps SIGHUP
// ignored). Once, from main(); later calls do nothing. The flag is lock-free, for any thread.
void InstallInterruptHandlers();           // once, from main()
const std::atomic<bool>* InterruptFlag();  // set by the first SIGINT/SIGTERM/SIGHUP/SIGXCPU
bool InterruptRequested();
// Adds the signals InstallInterruptHandlers handles to *set: for code that must block them a
// moment (atomic_file.cc, while a temporary file is made and registered for the cleanup).
void AddInterruptSignals(sigset_t* set);

}  // namespace boomerang::cli

#endif  // BOOMERANG_CLI_INTERRUPT_H_
