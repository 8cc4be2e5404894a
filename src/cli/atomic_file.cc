#include "cli/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "cli/fd_output_buffer.h"
#include "cli/interrupt.h"

namespace boomerang::cli {
namespace {

// The temporary file being written, for the second-signal handler: an interrupted run removes it
// before dying, so nothing half-written is ever left behind. A plain char array, because a
// handler may only touch lock-free data and call async-signal-safe functions (unlink).
char g_temporary_path[4096];
std::atomic<bool> g_temporary_active{false};
static_assert(std::atomic<bool>::is_always_lock_free);

// The most bytes of one directory entry on Linux file systems (NAME_MAX).
constexpr std::size_t kMaxNameBytes = 255;

std::string Words(int error_number) { return std::generic_category().message(error_number); }

}  // namespace

namespace internal {

void RemoveTemporaryFileNow() {
  if (g_temporary_active.load()) ::unlink(g_temporary_path);
}

void RegisterTemporaryFile(const std::filesystem::path& path) {
  const std::string& text = path.native();
  g_temporary_active.store(false);
  // A path too long for the buffer cannot be opened either (PATH_MAX is 4096).
  if (text.size() >= sizeof(g_temporary_path)) return;
  text.copy(g_temporary_path, text.size());
  g_temporary_path[text.size()] = '\0';
  g_temporary_active.store(true);
}

void ClearTemporaryFile() { g_temporary_active.store(false); }

}  // namespace internal

std::filesystem::path TemporaryPathFor(const std::filesystem::path& path, int attempt) {
  const std::filesystem::path parent =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // The process id keeps two concurrent runs from sharing a temporary file.
  const std::string suffix = attempt > 0 ? fmt::format(".tmp-{}-{}", ::getpid(), attempt)
                                         : fmt::format(".tmp-{}", ::getpid());
  std::string name = path.filename().native();
  name.resize(std::min(name.size(), kMaxNameBytes - 1 - suffix.size()));
  return parent / ("." + name + suffix);
}

int CreateTemporaryFileFor(const std::filesystem::path& path, int mode,
                           std::filesystem::path* temporary) {
  constexpr int kFlags = O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY;
  constexpr int kMaxAttempts = 100;
  // The interrupt signals wait while the file is made and registered, so that a second signal
  // never finds a file of ours that the cleanup does not know, nor removes one that is not ours.
  sigset_t interrupt_signals, saved;
  sigemptyset(&interrupt_signals);
  AddInterruptSignals(&interrupt_signals);
  ::pthread_sigmask(SIG_BLOCK, &interrupt_signals, &saved);
  int fd = -1;
  int error_number = EEXIST;
  for (int attempt = 0; attempt < kMaxAttempts && fd < 0 && error_number == EEXIST; ++attempt) {
    *temporary = TemporaryPathFor(path, attempt);
    fd = ::open(temporary->c_str(), kFlags, static_cast<mode_t>(mode));
    error_number = fd < 0 ? errno : 0;
  }
  if (fd >= 0) internal::RegisterTemporaryFile(*temporary);
  ::pthread_sigmask(SIG_SETMASK, &saved, nullptr);
  errno = error_number;
  return fd;
}

bool WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write, std::string* error) {
  std::filesystem::path temporary;
  const int fd = CreateTemporaryFileFor(path, 0666, &temporary);
  if (fd < 0) {
    *error = "cannot write " + path.string() + ": " + Words(errno);
    return false;
  }
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) {
    ::fchmod(fd, existing.st_mode & 07777);
  }
  std::string why;
  // Not watching the interrupt flag: the content is a finished result (see the header).
  FdOutputBuffer buffer(fd, nullptr);
  {
    std::ostream out(&buffer);
    try {
      write(out);
    } catch (const std::exception& e) {
      why = e.what();  // A writer that fails midway: nothing of its output may remain.
    } catch (...) {
      why = "the writer failed";
    }
  }
  if (why.empty() && !buffer.Flush()) why = Words(buffer.error());
  // close reports what the file system deferred (a full disk over NFS); EINTR still closes.
  if (::close(fd) != 0 && errno != EINTR && why.empty()) why = Words(errno);
  if (why.empty() && ::rename(temporary.c_str(), path.c_str()) != 0) why = Words(errno);
  if (!why.empty()) ::unlink(temporary.c_str());
  internal::ClearTemporaryFile();
  if (!why.empty()) {
    *error = "cannot write " + path.string() + ": " + why;
    return false;
  }
  return true;
}

}  // namespace boomerang::cli
