// Where the outputs go, end to end (docs/output.md): "-" is stdout; devices and FIFOs are
// written through, never replaced; a symlink's target is replaced and the link kept; anything
// else, a path that cannot be created, an output onto an input or onto another output is
// refused before any flight.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/output_path.h"
#include "cli_runner.h"
#include "simulated_clock.h"
#include "source_paths.h"

namespace boomerang {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::ProblemPath;
using testing::RunCli;

// An empty directory of the test's own, removed with its content at the end.
class FreshDirectory {
 public:
  explicit FreshDirectory(const std::string& name)
      : path_(fs::path(::testing::TempDir()) /
              ("cli_outputs_test_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  FreshDirectory(const FreshDirectory&) = delete;
  FreshDirectory& operator=(const FreshDirectory&) = delete;
  ~FreshDirectory() {
    std::error_code ignored;
    fs::permissions(path_, fs::perms::owner_all, ignored);
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t EntriesIn(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

bool IsCharacterDevice(const char* path) {
  struct stat info {};
  return ::lstat(path, &info) == 0 && S_ISCHR(info.st_mode);
}

bool IsFifo(const fs::path& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISFIFO(info.st_mode);
}

const std::string kStandard = ProblemPath("paper_standard.toml");
// Samples every 0.1 s: a CSV of a few kB, which a FIFO's buffer holds whole.
const std::string kSmallCsv = " --set simulation.output_interval=0.1";

// What was refused must have been refused before the flight: nothing on stdout.
void ExpectRefusedBeforeFlying(const CommandResult& r, const std::vector<std::string>& words) {
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.find("went out"), std::string::npos) << r.err;
  for (const std::string& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << w << r.err;
}

// Item 1. /dev/null and /dev/full are written through: /dev/null takes everything, /dev/full
// fails with the system's words; both are still the devices they were (as root, a rename would
// have replaced them by regular files).
TEST(CliOutputs, DevicesAreWrittenThroughAndNeverReplaced) {
  const CommandResult null_run = RunCli("simulate " + kStandard + " --csv /dev/null");
  EXPECT_EQ(null_run.exit_status, 0) << null_run.err;
  EXPECT_TRUE(IsCharacterDevice("/dev/null"));
  const CommandResult full = RunCli("simulate " + kStandard + " --csv /dev/full");
  EXPECT_EQ(full.exit_status, 2);
  EXPECT_NE(full.err.find("--csv /dev/full"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  EXPECT_NE(full.out.find("went out"), std::string::npos) << "the numbers are still printed";
  EXPECT_TRUE(IsCharacterDevice("/dev/full"));
  const CommandResult dispersion =
      RunCli("dispersion " + ProblemPath("paper_calm_dispersion.toml") +
             " --set dispersion.samples=5 --csv /dev/full");
  EXPECT_EQ(dispersion.exit_status, 2);
  EXPECT_NE(dispersion.err.find("--csv /dev/full: cannot write: No space left on device"),
            std::string::npos)
      << dispersion.err;
  EXPECT_TRUE(IsCharacterDevice("/dev/full"));
}

// Reads what a FIFO holds; the test keeps it open for reading and writing, so that neither the
// CLI's open nor this read ever waits.
class OpenFifo {
 public:
  explicit OpenFifo(const fs::path& path) {
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0) << std::strerror(errno);
    fd_ = ::open(path.c_str(), O_RDWR | O_NONBLOCK);
    EXPECT_GE(fd_, 0) << std::strerror(errno);
  }
  ~OpenFifo() { ::close(fd_); }
  OpenFifo(const OpenFifo&) = delete;
  OpenFifo& operator=(const OpenFifo&) = delete;
  std::string ReadAll() {
    std::string bytes;
    char buffer[4096];
    ssize_t n;
    while ((n = ::read(fd_, buffer, sizeof buffer)) > 0) bytes.append(buffer, n);
    return bytes;
  }

 private:
  int fd_ = -1;
};

TEST(CliOutputs, AFifoIsWrittenThroughDirectlyOrThroughASymlink) {
  const FreshDirectory fresh("fifo");
  const fs::path fifo_path = fresh.path() / "pipe.csv";
  OpenFifo fifo(fifo_path);
  const CommandResult r =
      RunCli("simulate " + kStandard + kSmallCsv + " --csv " + fifo_path.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string bytes = fifo.ReadAll();
  EXPECT_EQ(bytes.rfind("t_s,", 0), 0u) << bytes.substr(0, 200);
  EXPECT_EQ(bytes.back(), '\n');
  EXPECT_TRUE(IsFifo(fifo_path)) << "the FIFO must not be replaced by a file";

  const fs::path link = fresh.path() / "link.csv";
  fs::create_symlink("pipe.csv", link);
  const CommandResult through_link =
      RunCli("simulate " + kStandard + kSmallCsv + " --csv " + link.string());
  ASSERT_EQ(through_link.exit_status, 0) << through_link.err;
  EXPECT_EQ(fifo.ReadAll(), bytes) << "the same CSV, through the link";
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(IsFifo(fifo_path));
  EXPECT_EQ(EntriesIn(fresh.path()), 2u) << "no temporary file beside either";
}

TEST(CliOutputs, ASymlinkToAFileHasItsTargetReplacedAndStaysALink) {
  const FreshDirectory fresh("symlink");
  const fs::path target = fresh.path() / "target.csv";
  std::ofstream(target) << "old\n";
  const fs::path link = fresh.path() / "link.csv";
  fs::create_symlink("target.csv", link);
  const CommandResult r = RunCli("simulate " + kStandard + " --csv " + link.string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  ASSERT_TRUE(fs::is_symlink(link)) << "the link was replaced by a file";
  EXPECT_EQ(fs::read_symlink(link), fs::path("target.csv"));
  EXPECT_EQ(Contents(target).rfind("t_s,", 0), 0u);
  EXPECT_EQ(EntriesIn(fresh.path()), 2u) << "no temporary file left";
}

// A directory, a socket, a dangling symlink and a symlink loop cannot take an output: refused
// before the flight, with the option, the path and what is wrong.
TEST(CliOutputs, WhatIsNeitherAFileNorADeviceIsRefusedBeforeAnyWork) {
  const FreshDirectory fresh("refused");
  const fs::path& dir = fresh.path();
  const fs::path socket_path = dir / "socket.csv";
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(s, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(socket_path.string().size(), sizeof(address.sun_path));
  socket_path.string().copy(address.sun_path, socket_path.string().size());
  ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  fs::create_symlink("nowhere.csv", dir / "dangling.csv");
  fs::create_symlink("loop_b.csv", dir / "loop_a.csv");
  fs::create_symlink("loop_a.csv", dir / "loop_b.csv");
  fs::create_directory(dir / "folder.csv");
  const std::vector<std::pair<fs::path, std::string>> cases = {
      {socket_path, "is a socket"},
      {dir / "dangling.csv", "dangling symlink"},
      {dir / "loop_a.csv", "symlink loop"},
      {dir / "folder.csv", "is a directory"}};
  for (const auto& [path, why] : cases) {
    ExpectRefusedBeforeFlying(RunCli("simulate " + kStandard + " --csv " + path.string()),
                              {"--csv " + path.string(), why});
  }
  // The same rules for --plot and --report (a dangling link to a picture and a page).
  fs::create_symlink("nowhere.svg", dir / "dangling.svg");
  fs::create_symlink("nowhere.html", dir / "dangling.html");
  ExpectRefusedBeforeFlying(
      RunCli("simulate " + kStandard + " --plot " + (dir / "dangling.svg").string()),
      {"--plot " + (dir / "dangling.svg").string(), "dangling symlink"});
  ExpectRefusedBeforeFlying(RunCli("optimize " + ProblemPath("paper_calm.toml") + " --report " +
                                   (dir / "dangling.html").string()),
                            {"--report " + (dir / "dangling.html").string(), "dangling symlink"});
  // Nothing was replaced.
  struct stat info {};
  ASSERT_EQ(::lstat(socket_path.c_str(), &info), 0);
  EXPECT_TRUE(S_ISSOCK(info.st_mode));
  EXPECT_TRUE(fs::is_symlink(dir / "dangling.csv"));
  EXPECT_TRUE(fs::is_symlink(dir / "loop_a.csv"));
  EXPECT_EQ(EntriesIn(dir), 7u);
  ::close(s);
}

// "-" is stdout: the output's bytes there, the words on stderr; --json and a second "-" would
// both want stdout and are refused.
TEST(CliOutputs, DashIsStdoutAndTheWordsMoveToStderr) {
  const CommandResult r = RunCli("simulate " + kStandard + " --csv -");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("t_s,x_m,", 0), 0u) << r.out.substr(0, 200);
  EXPECT_EQ(r.out.find("went out"), std::string::npos);
  EXPECT_NE(r.err.find("went out"), std::string::npos) << r.err;
  // The same CSV as a file gets.
  const FreshDirectory fresh("dash");
  const fs::path csv = fresh.path() / "a.csv";
  ASSERT_EQ(RunCli("simulate " + kStandard + " --csv " + csv.string()).exit_status, 0);
  EXPECT_EQ(r.out, Contents(csv));

  ExpectRefusedBeforeFlying(RunCli("simulate " + kStandard + " --json --csv -"),
                            {"--json", "--csv -", "stdout"});
  ExpectRefusedBeforeFlying(RunCli("simulate " + kStandard + " --csv - --plot -"),
                            {"--csv - and --plot -", "only one output can go to stdout"});
  ExpectRefusedBeforeFlying(
      RunCli("dispersion " + ProblemPath("paper_calm_dispersion.toml") + " --json --csv -"),
      {"--json", "--csv -"});
}

// Item 2. An output onto the problem file, however spelt (the same path, "./", a hard link, a
// symlink), is refused before the flight, and the file stays as it was.
TEST(CliOutputs, AnOutputOntoTheProblemFileIsRefusedBeforeFlying) {
  const FreshDirectory fresh("onto_input");
  const fs::path& dir = fresh.path();
  const fs::path problem = dir / "a.toml";
  fs::copy_file(kStandard, problem);
  const std::string original = Contents(problem);
  fs::create_hard_link(problem, dir / "hard.csv");
  fs::create_symlink("a.toml", dir / "soft.csv");
  for (const fs::path& output :
       {problem, dir / "." / "a.toml", dir / "hard.csv", dir / "soft.csv"}) {
    for (const char* command : {"simulate", "optimize", "dispersion"}) {
      ExpectRefusedBeforeFlying(
          RunCli(std::string(command) + " " + problem.string() + " --csv " + output.string()),
          {"--csv " + output.string(), "the problem file"});
    }
  }
  EXPECT_EQ(Contents(problem), original);
  // Several problem files: each is an input (a problem file may have any name, even a page's).
  const fs::path second = dir / "b.html";
  fs::copy_file(kStandard, second);
  ExpectRefusedBeforeFlying(
      RunCli("simulate " + problem.string() + " " + second.string() + " --plot " +
             (dir / "c.svg").string() + " --report " + second.string()),
      {"--report " + second.string(), "is the problem file"});
  EXPECT_EQ(Contents(second), original);
}

// The polar table a problem reads (aerodynamics.polar_file, relative to the problem file).
TEST(CliOutputs, AnOutputOntoThePolarTableIsRefusedBeforeFlying) {
  const FreshDirectory fresh("onto_polar");
  const fs::path& dir = fresh.path();
  fs::create_directories(dir / "problems");
  fs::create_directories(dir / "polars");
  // A V reading the shipped section as a file, as a user's own polar would be read.
  std::ofstream(dir / "problems" / "v.toml")
      << "[boomerang]\nshape = \"v_shape\"\n[aerodynamics]\nmodel = \"blade_element\"\n"
      << "polar = \"table\"\npolar_file = \"../polars/azuma2004_fig5.csv\"\n";
  fs::copy_file(testing::SourceDir() + "/polars/azuma2004_fig5.csv",
                dir / "polars" / "azuma2004_fig5.csv");
  const std::string polar = Contents(dir / "polars" / "azuma2004_fig5.csv");
  const fs::path output = dir / "polars" / "azuma2004_fig5.csv";
  ExpectRefusedBeforeFlying(
      RunCli("simulate " + (dir / "problems" / "v.toml").string() + " --csv " + output.string()),
      {"--csv " + output.string(), "aerodynamics.polar_file"});
  EXPECT_EQ(Contents(output), polar);
}

// Two outputs on one file would lose one: refused, naming both, whether the file exists yet or
// not and however it is spelt.
TEST(CliOutputs, TwoOutputsOnOneFileAreRefusedBeforeFlying) {
  const FreshDirectory fresh("two_outputs");
  const fs::path& dir = fresh.path();
  const std::string x = (dir / "x.svg").string();
  ExpectRefusedBeforeFlying(RunCli("simulate " + kStandard + " --csv " + x + " --plot " + x),
                            {"--csv " + x + " and --plot " + x, "the same file"});
  const std::string y = (dir / "y.html").string();
  const std::string y_again = (dir / "." / "y.html").string();
  ExpectRefusedBeforeFlying(
      RunCli("simulate " + kStandard + " --csv " + y + " --report " + y_again),
      {"--csv " + y + " and --report " + y_again});
  // Existing, through a hard link: a picture and a page that are one file.
  std::ofstream(dir / "p.svg") << "old\n";
  fs::create_hard_link(dir / "p.svg", dir / "p.html");
  ExpectRefusedBeforeFlying(RunCli("simulate " + kStandard + " --plot " + (dir / "p.svg").string() +
                                   " --report " + (dir / "p.html").string()),
                            {"--plot", "--report", "the same file"});
  EXPECT_EQ(Contents(dir / "p.svg"), "old\n");
  EXPECT_EQ(EntriesIn(dir), 2u);
  // A character device may take several: /dev/null is asked to swallow both (a device has no
  // extension to tell the picture's format by: it gets an SVG).
  const CommandResult null_twice =
      RunCli("simulate " + kStandard + " --csv /dev/null --plot /dev/null");
  EXPECT_NE(null_twice.out.find("went out"), std::string::npos);
  EXPECT_EQ(null_twice.err.find("the same file"), std::string::npos) << null_twice.err;
  EXPECT_TRUE(IsCharacterDevice("/dev/null"));
}

// Item 3 (issue 11, item 8's last sentence). A path that cannot be created is refused before the
// flight, naming the option: found by creating the temporary file the write will use.
TEST(CliOutputs, AnOutputThatCannotBeCreatedIsRefusedBeforeAnyWork) {
  const FreshDirectory fresh("cannot_create");
  const std::string long_name = (fresh.path() / (std::string(300, 'a') + ".csv")).string();
  ExpectRefusedBeforeFlying(RunCli("simulate " + kStandard + " --csv " + long_name),
                            {"--csv " + fresh.path().string(), "File name too long"});
  ExpectRefusedBeforeFlying(RunCli("simulate " + kStandard + " --csv /proc/x.csv"),
                            {"--csv /proc/x.csv"});
  ExpectRefusedBeforeFlying(
      RunCli("optimize " + ProblemPath("paper_calm.toml") + " --plot /proc/x.svg"),
      {"--plot /proc/x.svg"});
  EXPECT_FALSE(fs::exists("/proc/x.csv"));
  // A read-only directory (root writes into one regardless, so only as another user).
  if (::geteuid() != 0) {
    const fs::path read_only = fresh.path() / "read_only";
    fs::create_directory(read_only);
    fs::permissions(read_only, fs::perms::owner_read | fs::perms::owner_exec);
    ExpectRefusedBeforeFlying(
        RunCli("simulate " + kStandard + " --csv " + (read_only / "a.csv").string()),
        {"--csv " + (read_only / "a.csv").string(), "Permission denied"});
    fs::permissions(read_only, fs::perms::owner_all);
  }
  EXPECT_EQ(EntriesIn(fresh.path()), ::geteuid() != 0 ? 1u : 0u) << "the probe left nothing";
}

// Item 11 of issue 27. A FIFO that nobody opens for reading held the finished command for ever:
// the open waits for a reader up to a limit (kFifoReaderWaitS, here 1 s of a simulated clock that
// advances 0.1 s a reading), then fails with the reason; with a reader it opens at once.
TEST(CliOutputs, AFifoWithoutAReaderIsGivenUpAfterTheWait) {
  const FreshDirectory fresh("fifo_no_reader");
  const fs::path fifo = fresh.path() / "out.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  testing::SimulatedClock clock(0.1);
  std::string why;
  EXPECT_EQ(cli::OpenFifoForWriting(fifo, clock, 1.0, &why), -1);
  EXPECT_EQ(why, "no process opened it for reading within 1 s");
  EXPECT_GE(clock.readings(), 10);
  EXPECT_LE(clock.readings(), 12) << "one reading to start, one a look";

  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  testing::SimulatedClock still;
  const int fd = cli::OpenFifoForWriting(fifo, still, 1.0, &why);
  EXPECT_GE(fd, 0) << why;
  EXPECT_EQ(::fcntl(fd, F_GETFL) & O_NONBLOCK, 0) << "the writes block again";
  ::close(fd);
  ::close(reader);
}

}  // namespace
}  // namespace boomerang
