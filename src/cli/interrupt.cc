#include "cli/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include "cli/atomic_file.h"
#include "plot/gnuplot_process.h"

namespace boomerang::cli {
namespace {

// A signal handler may only touch lock-free atomics.
static_assert(std::atomic<bool>::is_always_lock_free);
std::atomic<bool> g_interrupted{false};

// SIGXCPU is the soft CPU-time limit (ulimit -t): the work stops cleanly as for Ctrl-C, and the
// kernel's repeats of it every second until the hard limit are not a "second signal" (the hard
// limit is SIGKILL, which nothing outlives: raise it a little above the soft one to leave time
// to finish).
constexpr int kInterruptSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGXCPU};

// Async-signal-safe throughout: atomics, unlink, rmdir, kill, sigaction, sigprocmask, raise.
extern "C" void OnInterruptSignal(int signal_number) {
  const int saved_errno = errno;
  const bool first = !g_interrupted.exchange(true);
  if (!first && signal_number == SIGXCPU) {
    errno = saved_errno;
    return;
  }
  if (first) {
    // The first: the work sees the flag and stops cleanly. Say so, since finishing (judging and
    // flying the best throw so far) can take a moment.
    constexpr char kNote[] =
        "\nboomerang: interrupted: finishing with what was done so far (again to quit at once)\n";
    constexpr char kCpuNote[] =
        "\nboomerang: interrupted by the CPU-time limit (ulimit -t): finishing with what was "
        "done so far\n";
    ssize_t ignored = signal_number == SIGXCPU
                          ? ::write(STDERR_FILENO, kCpuNote, sizeof(kCpuNote) - 1)
                          : ::write(STDERR_FILENO, kNote, sizeof(kNote) - 1);
    (void)ignored;
    errno = saved_errno;
    return;
  }
  internal::RemoveTemporaryFileNow();
  plot::internal::KillGnuplotAndRemoveItsFilesNow();
  // Die by the signal itself, so that the parent (a shell, a script) sees how it ended.
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  ::sigaction(signal_number, &default_action, nullptr);
  sigset_t unblock;
  sigemptyset(&unblock);
  sigaddset(&unblock, signal_number);
  ::sigprocmask(SIG_UNBLOCK, &unblock, nullptr);
  ::raise(signal_number);
  ::_exit(128 + signal_number);  // Not reached: the default action of these signals ends us.
}

}  // namespace

void InstallInterruptHandlers() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = OnInterruptSignal;
    // All four are blocked while one is handled, so that a second signal arriving during the
    // first handler waits for it instead of running the cleanup on a half-set flag.
    sigemptyset(&action.sa_mask);
    for (int sig : kInterruptSignals) sigaddset(&action.sa_mask, sig);
    action.sa_flags = 0;  // No SA_RESTART: a blocked write to a FIFO returns EINTR.
    for (int sig : kInterruptSignals) {
      // A signal the caller ignores stays ignored: nohup's SIGHUP, the SIGINT of a job that a
      // script started in the background.
      struct sigaction current {};
      if (::sigaction(sig, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
      ::sigaction(sig, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

const std::atomic<bool>* InterruptFlag() { return &g_interrupted; }

bool InterruptRequested() { return g_interrupted.load(); }

void AddInterruptSignals(sigset_t* set) {
  for (int sig : kInterruptSignals) sigaddset(set, sig);
}

}  // namespace boomerang::cli
