#include "plot/gnuplot_process.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

extern char** environ;

namespace boomerang::plot {
namespace {

namespace fs = std::filesystem;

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
    } else {
      error_ =
          fmt::format("cannot create a temporary directory {}: {}", pattern, std::strerror(errno));
    }
  }
  ~TemporaryDirectory() {
    if (!path_.empty()) {
      std::error_code ignored;
      fs::remove_all(path_, ignored);
    }
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const fs::path& path() const { return path_; }
  const std::string& error() const { return error_; }

 private:
  fs::path path_;
  std::string error_;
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
                                  int height_px) {
  if (width_px < 100 || width_px > 10000 || height_px < 100 || height_px > 10000) {
    throw std::invalid_argument("RenderWithGnuplot: the picture size must be in [100, 10000] px");
  }
  const std::optional<fs::path> gnuplot = FindExecutableOnPath("gnuplot");
  if (!gnuplot) return Failure(RenderStatus::kGnuplotMissing, GnuplotMissingMessage());

  const TemporaryDirectory directory;
  if (directory.path().empty()) return Failure(RenderStatus::kSystemError, directory.error());
  const fs::path script_path = directory.path() / "plot.gp";
  {
    std::ofstream script(script_path, std::ios::binary);
    script << GnuplotTerminalLines(format, width_px, height_px) << script_body
           << "\nunset output\n";
    script.flush();
    if (!script) {
      return Failure(RenderStatus::kSystemError,
                     fmt::format("cannot write the gnuplot script {}", script_path.string()));
    }
  }

  // gnuplot runs in the temporary directory with stdin and stdout on /dev/null and stderr into
  // a file there, so that nothing it prints reaches our stdout.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string stderr_path = (directory.path() / "gnuplot-stderr.txt").string();
  const std::string directory_text = directory.path().string();
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addchdir_np(&actions, directory_text.c_str());
  std::string program = gnuplot->string();
  std::string default_settings = "-d";
  std::string script_name = "plot.gp";
  char* argv[] = {program.data(), default_settings.data(), script_name.data(), nullptr};
  pid_t pid = 0;
  const int spawn_error = ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    return Failure(RenderStatus::kSystemError,
                   fmt::format("cannot run {}: {}", program, std::strerror(spawn_error)));
  }
  int wait_status = 0;
  while (::waitpid(pid, &wait_status, 0) < 0) {
    if (errno != EINTR) {
      return Failure(RenderStatus::kSystemError,
                     fmt::format("cannot wait for {}: {}", program, std::strerror(errno)));
    }
  }
  std::string gnuplot_stderr;
  ReadWholeFile(stderr_path, &gnuplot_stderr);
  const std::string said = Tail(gnuplot_stderr, 8);
  if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0) {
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

}  // namespace boomerang::plot
