#include "cli/atomic_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace boomerang::cli {
namespace {

// The temporary file being written, for the signal handler: an interrupted run (Ctrl-C, kill)
// removes it before dying, so nothing half-written is ever left behind. A plain char array,
// because a handler may only touch lock-free data and call async-signal-safe functions (unlink).
char g_temporary_path[4096];
std::atomic<bool> g_temporary_active{false};

extern "C" void RemoveTemporaryAndDie(int signal_number) {
  if (g_temporary_active.load()) ::unlink(g_temporary_path);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

void InstallHandlersOnce() {
  static const bool installed = [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, RemoveTemporaryAndDie);
    return true;
  }();
  (void)installed;
}

class TemporaryGuard {
 public:
  explicit TemporaryGuard(const std::filesystem::path& path) {
    InstallHandlersOnce();
    const std::string text = path.string();
    const size_t n = std::min(text.size(), sizeof(g_temporary_path) - 1);
    text.copy(g_temporary_path, n);
    g_temporary_path[n] = '\0';
    g_temporary_active.store(true);
  }
  ~TemporaryGuard() { g_temporary_active.store(false); }
  TemporaryGuard(const TemporaryGuard&) = delete;
  TemporaryGuard& operator=(const TemporaryGuard&) = delete;
};

}  // namespace

bool WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write, std::string* error) {
  namespace fs = std::filesystem;
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  // The process id keeps two concurrent runs from sharing a temporary file.
  std::string temporary_name = path.filename().string();
  temporary_name.insert(0, 1, '.');
  temporary_name.append(".tmp-").append(std::to_string(::getpid()));
  const fs::path temporary = parent / temporary_name;
  const TemporaryGuard guard(temporary);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      *error = "cannot write " + path.string() + ": " + std::strerror(errno);
      return false;
    }
    try {
      write(out);
    } catch (const std::exception& e) {
      // A writer that fails midway: nothing of its output may remain.
      *error = "cannot write " + path.string() + ": " + e.what();
      out.close();
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return false;
    }
    out.flush();
    if (!out) {
      *error = "cannot write " + path.string() + ": write failed";
      out.close();
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return false;
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    *error = "cannot write " + path.string() + ": " + ec.message();
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return false;
  }
  return true;
}

bool CheckOutputPath(std::string_view option, const std::filesystem::path& path,
                     std::string* error) {
  if (path.empty()) return true;
  std::error_code ec;
  const std::filesystem::path directory =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (std::filesystem::is_directory(path, ec)) {
    *error = fmt::format("{} {}: is a directory; give a file name", option, path.string());
    return false;
  }
  if (!std::filesystem::is_directory(directory, ec)) {
    *error = fmt::format("{} {}: the directory {} does not exist", option, path.string(),
                         directory.string());
    return false;
  }
  if (::access(directory.c_str(), W_OK | X_OK) != 0) {
    *error = fmt::format("{} {}: cannot write into {}: {}", option, path.string(),
                         directory.string(), std::strerror(errno));
    return false;
  }
  return true;
}

}  // namespace boomerang::cli
