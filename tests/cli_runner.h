// Runs the `boomerang` binary as a user would (through the shell), for the end-to-end tests.
#ifndef BOOMERANG_TESTS_CLI_RUNNER_H_
#define BOOMERANG_TESTS_CLI_RUNNER_H_

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "source_paths.h"

extern char** environ;

namespace boomerang::testing {

struct CommandResult {
  int exit_status = -1;
  std::string out;
  std::string err;
};

// Runs `command` through the shell with stdout captured and stderr sent to a file of its own
// (ctest runs tests in parallel processes: each call gets its own). exit_status is -1 when the
// command died by a signal.
inline CommandResult RunShellCommand(const std::string& command) {
  static int calls = 0;
  const std::filesystem::path err_file =
      std::filesystem::path(::testing::TempDir()) /
      ("boomerang_cli_stderr_" + std::to_string(::getpid()) + "_" + std::to_string(++calls));
  CommandResult result;
  FILE* pipe = popen((command + " 2>" + err_file.string()).c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  std::stringstream ss;
  ss << err.rdbuf();
  result.err = ss.str();
  std::filesystem::remove(err_file);
  return result;
}

// Runs the CLI with the given arguments (already shell-quoted where needed). environment is put
// before the command, e.g. "PATH=/some/dir" (variable assignments for that run only).
inline CommandResult RunCli(const std::string& arguments, const std::string& environment = "") {
  return RunShellCommand((environment.empty() ? "" : environment + " ") + CliPath() + " " +
                         arguments);
}

// Runs `script` with sh, the CLI's path in $B (for what RunCli cannot say: a limit set with
// ulimit, a redirection of stdout, `exec` to keep the shell's process id).
inline CommandResult RunCliScript(const std::string& script) {
  std::string quoted;
  for (char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return RunShellCommand("B='" + CliPath() + "' sh -c '" + quoted + "'");
}

// For commands whose answer a test checks: a wall-clock limit (a day) that cannot bind, so that
// the answer does not depend on how loaded the machine is (issue 11).
inline constexpr const char* kNoTimeLimit = " --set optimize.max_time_s=86400";
// The same for the family's own limit (family.max_time_s, 300 s by default).
inline constexpr const char* kNoFamilyTimeLimit = " --set family.max_time_s=86400";
// The same as arguments, for the family's limit too: for commands that only a signal the test
// sends may end (the verdict then depends on the signal, never on the clock).
inline std::vector<std::string> NoTimeLimitArguments() {
  return {"--set", "optimize.max_time_s=86400", "--set", "family.max_time_s=86400"};
}

inline std::string ProblemPath(const std::string& name) {
  return SourceDir() + "/problems/" + name;
}

// An empty directory `name` in the tests' temporary directory (emptied first if it exists).
inline std::filesystem::path FreshTestDirectory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A path in a directory of the tests' temporary directory (created), named `directory`.
inline std::filesystem::path TempPath(const std::string& name,
                                      const std::string& directory = "boomerang_cli_test") {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / directory;
  std::filesystem::create_directories(dir);
  return dir / name;
}

// A CLI run in the background, for the tests that signal it: started without a shell, so that
// pid is the boomerang process itself; stdout and stderr go to files.
struct RunningCli {
  pid_t pid = -1;
  std::filesystem::path out_file;
  std::filesystem::path err_file;
};

// Starts the CLI with these arguments and environment (the test's own, with each "NAME=value" of
// `environment` added or replacing NAME).
inline RunningCli StartCli(const std::vector<std::string>& arguments,
                           const std::vector<std::string>& environment = {}) {
  static int starts = 0;
  RunningCli running;
  const std::string stem = std::string("boomerang_cli_bg_") + std::to_string(::getpid()) + "_" +
                           std::to_string(++starts);
  running.out_file = std::filesystem::path(::testing::TempDir()) / (stem + ".out");
  running.err_file = std::filesystem::path(::testing::TempDir()) / (stem + ".err");
  std::vector<std::string> env = environment;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const std::string& given : environment) {
      replaced = replaced || given.substr(0, given.find('=')) == name;
    }
    if (!replaced) env.push_back(entry);
  }
  std::vector<std::string> argv_text = {CliPath()};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv, envp;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string out = running.out_file.string();
  const std::string err = running.err_file.string();
  running.pid = ::fork();
  if (running.pid == 0) {
    // Only async-signal-safe calls between fork and execve.
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (out_fd < 0 || err_fd < 0 || ::dup2(out_fd, 1) < 0 || ::dup2(err_fd, 2) < 0) ::_exit(126);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  return running;
}

// Waits for the run to end; *wait_status gets waitpid's status. The output files are removed.
inline CommandResult FinishCli(const RunningCli& running, int* wait_status) {
  CommandResult result;
  int status = 0;
  while (::waitpid(running.pid, &status, 0) < 0 && errno == EINTR) {
  }
  *wait_status = status;
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  for (auto [file, text] :
       {std::pair{&running.out_file, &result.out}, std::pair{&running.err_file, &result.err}}) {
    std::ifstream in(*file);
    std::stringstream ss;
    ss << in.rdbuf();
    *text = ss.str();
    std::filesystem::remove(*file);
  }
  return result;
}

// Waits until path exists, for up to a minute (a bound for a broken run, far above any normal
// wait, so that the verdict does not depend on the machine's speed).
inline bool WaitForFile(const std::filesystem::path& path) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(path)) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// Waits until the file at path contains text, for up to a minute (as WaitForFile): for a
// progress line that says a run is under way.
inline bool WaitForText(const std::filesystem::path& path, const std::string& text) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (true) {
    std::ifstream in(path);
    const std::string content((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
    if (content.find(text) != std::string::npos) return true;
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// True when the process has ended: gone, or a zombie nobody has reaped yet (a container's init
// may never reap the orphans it inherits).
inline bool ProcessHasEnded(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const size_t paren = text.rfind(')');
  return paren == std::string::npos || paren + 2 >= text.size() || text[paren + 2] == 'Z' ||
         text[paren + 2] == 'X';
}

// Waits (up to a minute, as WaitForFile) for the process to end.
inline bool WaitUntilProcessHasEnded(pid_t pid) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!ProcessHasEnded(pid)) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// Waits (up to a minute, as WaitForFile) until the process runs the boomerang binary (its exec
// done) and sleeps inside a system call: blocked, e.g. opening a FIFO that has no writer.
inline bool WaitUntilBlocked(pid_t pid) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const std::string proc = "/proc/" + std::to_string(pid);
  while (true) {
    std::error_code ec;
    const bool ours = std::filesystem::read_symlink(proc + "/exe", ec) ==
                      std::filesystem::weakly_canonical(CliPath(), ec);
    std::ifstream stat(proc + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const size_t paren = text.rfind(')');
    if (ours && paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] == 'S') {
      return true;
    }
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// A fake gnuplot: writes its process id into pid_file (whole, by a rename) and then sleeps for
// ten minutes without drawing anything, as a gnuplot that never returns would. Its directory
// goes first on PATH.
inline void WriteSleepingGnuplot(const std::filesystem::path& directory,
                                 const std::filesystem::path& pid_file) {
  std::filesystem::create_directories(directory);
  const std::filesystem::path script = directory / "gnuplot";
  std::ofstream(script) << "#!/bin/sh\n"
                        << "echo $$ > '" << pid_file.string() << ".part'\n"
                        << "mv '" << pid_file.string() << ".part' '" << pid_file.string() << "'\n"
                        << "exec sleep 600\n";
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
}

// The process id a fake gnuplot wrote, or -1.
inline pid_t ReadPid(const std::filesystem::path& pid_file) {
  std::ifstream in(pid_file);
  long pid = -1;
  in >> pid;
  return static_cast<pid_t>(pid);
}

}  // namespace boomerang::testing

#endif  // BOOMERANG_TESTS_CLI_RUNNER_H_
