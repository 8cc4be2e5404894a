#include "cli/process_guards.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <iostream>
#include <system_error>

namespace boomerang::cli {
namespace {

bool g_stdout_failure_reported = false;
bool g_stdout_was_closed = false;  // held by the read-only /dev/null below

}  // namespace

void GuardStandardDescriptorsAndSignals() {
  // open() takes the lowest free number, so filling 0, 1, 2 in order puts each /dev/null where a
  // closed descriptor was. Read-only: a write to the placeholder of stdout fails and is reported.
  for (int fd = STDIN_FILENO; fd <= STDERR_FILENO; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    if (fd == STDOUT_FILENO) g_stdout_was_closed = true;
    const int placeholder = ::open("/dev/null", O_RDONLY);
    if (placeholder >= 0 && placeholder != fd) {
      ::dup2(placeholder, fd);
      ::close(placeholder);
    }
  }
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGPIPE, &ignore, nullptr);
  ::sigaction(SIGXFSZ, &ignore, nullptr);
}

bool CheckStandardOutput() {
  // std::cout writes through stdio (sync_with_stdio), so its failure is stdout's: the errno of the
  // write that failed is read right after each flush.
  errno = 0;
  std::cout.flush();
  int error_number = std::cout ? 0 : errno;
  errno = 0;
  if (std::fflush(stdout) != 0 && error_number == 0) error_number = errno;
  if (std::cout && !std::ferror(stdout)) return true;
  if (!g_stdout_failure_reported) {
    g_stdout_failure_reported = true;
    std::cerr << "boomerang: cannot write to stdout: "
              << (g_stdout_was_closed ? std::string("stdout is closed (>&-)")
                  : error_number != 0 ? std::generic_category().message(error_number)
                                      : std::string("the write failed"))
              << "; the answer is lost\n";
  }
  return false;
}

}  // namespace boomerang::cli
