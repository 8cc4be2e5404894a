#include "plot/gnuplot_process.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

extern char** environ;

namespace boomerang::plot {
namespace {

namespace fs = std::filesystem;

// The files gnuplot's directory ever holds: the script, gnuplot's stderr, the picture.
constexpr const char* kScriptName = "plot.gp";
constexpr const char* kStderrName = "gnuplot-stderr.txt";
constexpr const char* kDirectoryFiles[] = {kScriptName, kStderrName, "picture.svg", "picture.png"};
constexpr std::size_t kFileCount = std::size(kDirectoryFiles);

// What internal::KillGnuplotAndRemoveItsFilesNow() needs, kept where a signal handler may read
// it: lock-free atomics and fixed arrays, filled before they are marked active.
constexpr std::size_t kMaxPathBytes = 4096;
static_assert(std::atomic<pid_t>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);
struct EmergencyRecord {
  std::atomic<bool> claimed{false};           // One drawing at a time is recorded.
  std::atomic<bool> directory_active{false};  // The paths below are complete.
  std::atomic<pid_t> child{0};                // gnuplot while it runs, else 0.
  char directory[kMaxPathBytes] = {};
  char files[kFileCount][kMaxPathBytes + 32] = {};
};
EmergencyRecord g_emergency;

// The private directory of one drawing; removed with everything in it when the drawing ends.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = (base != nullptr && *base != '\0') ? base : "/tmp";
    pattern += "/boomerang-plot.XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (::mkdtemp(buffer.data()) != nullptr) {
      path_ = buffer.data();
      Record();
    } else {
      error_ =
          fmt::format("cannot create a temporary directory {}: {}", pattern, std::strerror(errno));
    }
  }
  ~TemporaryDirectory() {
    if (recorded_) {
      g_emergency.directory_active.store(false);
      g_emergency.claimed.store(false);
    }
    if (!path_.empty()) {
      std::error_code ignored;
      fs::remove_all(path_, ignored);
    }
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const fs::path& path() const { return path_; }
  const std::string& error() const { return error_; }
  // Whether the emergency cleanup knows this drawing (and so its child, once set).
  bool recorded() const { return recorded_; }

 private:
  void Record() {
    const std::string& text = path_.native();
    if (text.size() >= kMaxPathBytes) return;
    bool expected = false;
    if (!g_emergency.claimed.compare_exchange_strong(expected, true)) return;
    text.copy(g_emergency.directory, text.size());
    g_emergency.directory[text.size()] = '\0';
    for (std::size_t k = 0; k < kFileCount; ++k) {
      const std::string file = text + "/" + kDirectoryFiles[k];
      file.copy(g_emergency.files[k], file.size());
      g_emergency.files[k][file.size()] = '\0';
    }
    g_emergency.directory_active.store(true);
    recorded_ = true;
  }

  fs::path path_;
  std::string error_;
  bool recorded_ = false;
};

bool ReadWholeFile(const fs::path& path, std::string* content) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *content = ss.str();
  return true;
}

// The last non-blank lines of gnuplot's stderr: its error names the script line and the
// problem.
std::string Tail(const std::string& text, size_t max_lines) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  }
  std::string tail;
  for (size_t i = lines.size() > max_lines ? lines.size() - max_lines : 0; i < lines.size(); ++i) {
    if (!tail.empty()) tail += '\n';
    tail += lines[i];
  }
  return tail;
}

RenderedPicture Failure(RenderStatus status, std::string message) {
  RenderedPicture result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

// Everything the child needs, made before fork: after it, in a process that may have threads,
// the child may only make async-signal-safe calls until execve.
struct ChildPlan {
  std::string program;
  std::string directory;
  std::string stderr_path;
  std::vector<std::string> arguments;
  bool recorded = false;  // Whether the child goes into g_emergency (TemporaryDirectory::recorded).
};

// The child's side of fork: never returns. Reports a failure before execve as its errno on
// report_fd (close-on-exec, so a successful execve reports nothing).
[[noreturn]] void BecomeGnuplot(const ChildPlan& plan, char* const argv[], pid_t parent,
                                const sigset_t& parent_mask, int report_fd) {
  const auto fail = [report_fd]() {
    const int error_number = errno;
    [[maybe_unused]] const ssize_t n = ::write(report_fd, &error_number, sizeof error_number);
    ::_exit(127);
  };
  // The parent's handlers (cli/interrupt.cc) must not run here; execve would reset them, but a
  // signal could come before it. Every signal is still blocked (the parent blocked them).
  for (int sig = 1; sig < NSIG; ++sig) {
    struct sigaction action {};
    if (::sigaction(sig, nullptr, &action) != 0) continue;
    // SIGPIPE and SIGXFSZ are ignored by boomerang itself (cli/process_guards.h), not by gnuplot.
    const bool ours_ignored = sig == SIGPIPE || sig == SIGXFSZ;
    if (action.sa_handler == SIG_DFL || (action.sa_handler == SIG_IGN && !ours_ignored)) continue;
    action.sa_handler = SIG_DFL;
    action.sa_flags = 0;
    sigemptyset(&action.sa_mask);
    ::sigaction(sig, &action, nullptr);
  }
  // A group of its own: a Ctrl-C at the terminal reaches boomerang only, and stopping gnuplot
  // reaches whatever it started.
  ::setpgid(0, 0);
#ifdef __linux__
  // Killed when boomerang dies, however it dies. The parent may have died before this line:
  // then the parent is no longer `parent`, and the child ends itself.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) fail();
  if (::getppid() != parent) ::_exit(127);
#endif
  ::sigprocmask(SIG_SETMASK, &parent_mask, nullptr);
  const int null_fd = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  if (null_fd < 0 || ::dup2(null_fd, STDIN_FILENO) < 0 || ::dup2(null_fd, STDOUT_FILENO) < 0) {
    fail();
  }
  const int stderr_fd =
      ::open(plan.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (stderr_fd < 0 || ::dup2(stderr_fd, STDERR_FILENO) < 0) fail();
  if (::chdir(plan.directory.c_str()) != 0) fail();
  ::execve(plan.program.c_str(), argv, environ);
  fail();
  ::_exit(127);  // Not reached.
}

// Starts gnuplot; its pid, or -1 with the reason in *error.
pid_t StartGnuplot(const ChildPlan& plan, std::string* error) {
  std::vector<std::string> arguments = plan.arguments;
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    *error = fmt::format("cannot run {}: {}", plan.program, std::strerror(errno));
    return -1;
  }
  // Signals wait until the child has dropped the parent's handlers (and the parent has recorded
  // the child for the emergency cleanup).
  sigset_t all, parent_mask;
  sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &parent_mask);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(report[0]);
    BecomeGnuplot(plan, argv.data(), parent, parent_mask, report[1]);
  }
  const int fork_error = errno;
  if (pid > 0) {
    ::setpgid(pid, pid);  // Also here, so that the group exists before we may signal it.
    if (plan.recorded) g_emergency.child.store(pid);
  }
  ::pthread_sigmask(SIG_SETMASK, &parent_mask, nullptr);
  ::close(report[1]);
  if (pid < 0) {
    ::close(report[0]);
    *error = fmt::format("cannot run {}: {}", plan.program, std::strerror(fork_error));
    return -1;
  }
  int child_error = 0;
  ssize_t n;
  do {
    n = ::read(report[0], &child_error, sizeof child_error);
  } while (n < 0 && errno == EINTR);
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof child_error)) {
    int ignored_status;
    while (::waitpid(pid, &ignored_status, 0) < 0 && errno == EINTR) {
    }
    if (plan.recorded) g_emergency.child.store(0);
    *error = fmt::format("cannot run {}: {}", plan.program, std::strerror(child_error));
    return -1;
  }
  return pid;
}

// SIGTERM to gnuplot's group, SIGKILL after the grace if it is still there, then reaped.
void StopAndReap(pid_t pid) {
  const auto signal_group = [pid](int sig) {
    if (::kill(-pid, sig) != 0) ::kill(pid, sig);
  };
  signal_group(SIGTERM);
  const auto grace_end =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kGnuplotStopGraceS);
  int status = 0;
  while (std::chrono::steady_clock::now() < grace_end) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) {
      signal_group(SIGKILL);  // Whatever gnuplot started goes with it.
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  signal_group(SIGKILL);
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}

enum class Ending { kExited, kTimedOut, kInterrupted, kWaitFailed };

// Polls gnuplot until it ends, the time limit passes or the interrupt flag is raised; in the
// last two cases gnuplot is stopped and reaped. *wait_status is set for kExited.
Ending WaitForGnuplot(pid_t pid, const GnuplotRun& run, int* wait_status) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(run.time_limit_s));
  for (;;) {
    const pid_t r = ::waitpid(pid, wait_status, WNOHANG);
    if (r == pid) return Ending::kExited;
    if (r < 0 && errno != EINTR) return Ending::kWaitFailed;
    if (run.interrupt != nullptr && run.interrupt->load()) {
      StopAndReap(pid);
      return Ending::kInterrupted;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      StopAndReap(pid);
      return Ending::kTimedOut;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

std::optional<fs::path> FindExecutableOnPath(std::string_view name) {
  const char* path_variable = std::getenv("PATH");
  if (path_variable == nullptr) return std::nullopt;
  const std::string_view directories(path_variable);
  size_t begin = 0;
  while (begin <= directories.size()) {
    size_t end = directories.find(':', begin);
    if (end == std::string_view::npos) end = directories.size();
    const std::string_view directory = directories.substr(begin, end - begin);
    const fs::path candidate = fs::path(directory.empty() ? "." : std::string(directory)) / name;
    struct stat info {};
    if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    begin = end + 1;
  }
  return std::nullopt;
}

std::string GnuplotMissingMessage() {
  return "cannot draw the picture: gnuplot was not found on PATH. Install it with "
         "`apt-get install gnuplot-nox` (Debian package gnuplot-nox).";
}

std::string GnuplotTerminalLines(PictureFormat format, int width_px, int height_px) {
  switch (format) {
    case PictureFormat::kPng:
      return fmt::format(
          "set terminal pngcairo size {},{} noenhanced font 'Sans,10' background rgb '#ffffff'\n"
          "set output 'picture.png'\n",
          width_px, height_px);
    case PictureFormat::kSvg:
      break;
  }
  return fmt::format(
      "set terminal svg size {},{} dynamic noenhanced font 'Helvetica,12' "
      "background rgb '#ffffff'\n"
      "set output 'picture.svg'\n",
      width_px, height_px);
}

RenderedPicture RenderWithGnuplot(std::string_view script_body, PictureFormat format, int width_px,
                                  int height_px, const GnuplotRun& run) {
  if (width_px < 100 || width_px > 10000 || height_px < 100 || height_px > 10000) {
    throw std::invalid_argument("RenderWithGnuplot: the picture size must be in [100, 10000] px");
  }
  if (!std::isfinite(run.time_limit_s) || run.time_limit_s <= 0.0) {
    throw std::invalid_argument("RenderWithGnuplot: the time limit must be finite and > 0 s");
  }
  const std::optional<fs::path> gnuplot = FindExecutableOnPath("gnuplot");
  if (!gnuplot) return Failure(RenderStatus::kGnuplotMissing, GnuplotMissingMessage());
  if (run.interrupt != nullptr && run.interrupt->load()) {
    return Failure(RenderStatus::kInterrupted, "interrupted before gnuplot was started");
  }

  const TemporaryDirectory directory;
  if (directory.path().empty()) return Failure(RenderStatus::kSystemError, directory.error());
  const fs::path script_path = directory.path() / kScriptName;
  {
    std::ofstream script(script_path, std::ios::binary);
    // The errno of the write that failed ("File too large" under ulimit -f, "No space left on
    // device") is the reason; ofstream keeps none of its own.
    errno = 0;
    script << GnuplotTerminalLines(format, width_px, height_px) << script_body
           << "\nunset output\n";
    script.flush();
    if (!script) {
      const int error_number = errno;
      return Failure(RenderStatus::kSystemError,
                     fmt::format("cannot write the gnuplot script {}{}", script_path.string(),
                                 error_number != 0 ? ": " + std::string(std::strerror(error_number))
                                                   : std::string()));
    }
  }

  // gnuplot runs in the temporary directory with stdin and stdout on /dev/null and stderr into
  // a file there, so that nothing it prints reaches our stdout.
  const ChildPlan plan{gnuplot->string(),
                       directory.path().string(),
                       (directory.path() / kStderrName).string(),
                       {gnuplot->string(), "-d", kScriptName},
                       directory.recorded()};
  std::string error;
  const pid_t pid = StartGnuplot(plan, &error);
  if (pid < 0) return Failure(RenderStatus::kSystemError, error);
  int wait_status = 0;
  const Ending ending = WaitForGnuplot(pid, run, &wait_status);
  if (plan.recorded) g_emergency.child.store(0);
  const std::string& program = plan.program;
  switch (ending) {
    case Ending::kExited:
      break;
    case Ending::kTimedOut:
      return Failure(RenderStatus::kTimedOut,
                     fmt::format("gnuplot ({}) did not finish within {:g} s; it was stopped and "
                                 "nothing was drawn",
                                 program, run.time_limit_s));
    case Ending::kInterrupted:
      return Failure(
          RenderStatus::kInterrupted,
          fmt::format("interrupted: gnuplot ({}) was stopped and nothing was drawn", program));
    case Ending::kWaitFailed:
      return Failure(RenderStatus::kSystemError,
                     fmt::format("cannot wait for {}: {}", program, std::strerror(errno)));
  }
  std::string gnuplot_stderr;
  ReadWholeFile(plan.stderr_path, &gnuplot_stderr);
  const std::string said = Tail(gnuplot_stderr, 8);
  if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0) {
    // A Ctrl-C that reached gnuplot directly ended it: say so rather than "failed".
    if (run.interrupt != nullptr && run.interrupt->load()) {
      return Failure(RenderStatus::kInterrupted,
                     fmt::format("interrupted: gnuplot ({}) ended and nothing was drawn", program));
    }
    const std::string how = WIFEXITED(wait_status)
                                ? fmt::format("exit status {}", WEXITSTATUS(wait_status))
                                : fmt::format("signal {}", WTERMSIG(wait_status));
    return Failure(RenderStatus::kGnuplotFailed,
                   fmt::format("gnuplot ({}) failed with {}{}{}", program, how,
                               said.empty() ? "" : ":\n", said));
  }
  RenderedPicture result;
  const fs::path picture_path =
      directory.path() / (format == PictureFormat::kPng ? "picture.png" : "picture.svg");
  if (!ReadWholeFile(picture_path, &result.bytes) || result.bytes.empty()) {
    return Failure(RenderStatus::kGnuplotFailed,
                   fmt::format("gnuplot ({}) exited normally but drew no picture{}{}", program,
                               said.empty() ? "" : ":\n", said));
  }
  result.status = RenderStatus::kOk;
  return result;
}

namespace internal {

void KillGnuplotAndRemoveItsFilesNow() {
  const pid_t child = g_emergency.child.load();
  if (child > 0) {
    ::kill(-child, SIGKILL);
    ::kill(child, SIGKILL);
  }
  if (g_emergency.directory_active.load()) {
    for (const char* file : g_emergency.files) ::unlink(file);
    ::rmdir(g_emergency.directory);
  }
}

}  // namespace internal
}  // namespace boomerang::plot
