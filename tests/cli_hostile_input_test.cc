// The second hostile sweep (issue 27), end to end: what a careless or hostile user, a shell's
// limits or a closed descriptor do to the command line. Each test failed on the binary of before
// its fix (docs/reliability.md, "The second sweep"): an error is exit 2 naming the option, key or
// file with the system's words; an interrupted or cut-short answer exits 1 and says what is
// unknown as unknown; nothing half-written is left; no input is touched.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "source_paths.h"

namespace boomerang {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::ProblemPath;
using testing::RunCli;
using testing::RunCliScript;

// Under AddressSanitizer a virtual-memory limit (ulimit -v) stops the process before main: its
// shadow memory alone reserves terabytes. The tests that set one are run by the first pass.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

#define SKIP_UNDER_ADDRESS_SANITIZER()                                                     \
  if (kAddressSanitizer) {                                                                 \
    GTEST_SKIP() << "ulimit -v cannot run under AddressSanitizer; the first pass runs it"; \
  }

const std::string kStandard = ProblemPath("paper_standard.toml");
const std::string kCalmDispersion = ProblemPath("paper_calm_dispersion.toml");

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> EntriesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  return names;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// 1. A write to stdout that fails is an error, for every command: the answer is lost and the
// caller must not be told it succeeded.
TEST(HostileSweep, AFailedWriteToStdoutIsAnErrorForEveryCommand) {
  const std::vector<std::string> commands = {
      "simulate " + kStandard + " --json",
      "simulate " + kStandard,
      "optimize " + ProblemPath("paper_calm.toml") + testing::kNoTimeLimit + " --quiet",
      "dispersion " + kCalmDispersion + " --set dispersion.samples=20 --quiet",
      "--help",
  };
  for (const std::string& command : commands) {
    const CommandResult full = RunCliScript("exec $B " + command + " >/dev/full");
    EXPECT_EQ(full.exit_status, 2) << command << "\n" << full.err;
    EXPECT_TRUE(Contains(full.err, "cannot write to stdout: No space left on device"))
        << command << "\n"
        << full.err;
    const CommandResult closed = RunCliScript("exec $B " + command + " >&-");
    EXPECT_EQ(closed.exit_status, 2) << command << "\n" << closed.err;
    EXPECT_TRUE(Contains(closed.err, "cannot write to stdout")) << command << "\n" << closed.err;
  }
}

// 1. With stdout closed, the next file opened would take its number (and the answer's bytes):
// it is held by a read-only /dev/null, the lost answer stops the command before its other
// outputs, and no file receives the JSON.
TEST(HostileSweep, AClosedStdoutLendsItsNumberToNoFile) {
  const fs::path dir = testing::FreshTestDirectory("hostile_closed_stdout");
  const fs::path csv = dir / "flight.csv";
  const CommandResult r =
      RunCliScript("exec $B simulate " + kStandard + " --json --csv " + csv.string() + " >&-");
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "cannot write to stdout: stdout is closed (>&-)")) << r.err;
  EXPECT_TRUE(EntriesIn(dir).empty()) << "an output was written after the answer was lost";
}

// 2. A path that is stdout itself (/dev/stdout, or the file stdout is redirected to) follows the
// rules of "-": refused beside --json, and otherwise the words move to stderr.
TEST(HostileSweep, DevStdoutIsStdout) {
  const fs::path dir = testing::FreshTestDirectory("hostile_dev_stdout");
  const fs::path out = dir / "out.json";
  const CommandResult both =
      RunCliScript("exec $B simulate " + kStandard + " --json --csv /dev/stdout > " + out.string());
  EXPECT_EQ(both.exit_status, 2) << both.err;
  EXPECT_TRUE(Contains(both.err, "--json and --csv /dev/stdout: both want stdout")) << both.err;
  const CommandResult same_file = RunCliScript("exec $B simulate " + kStandard + " --json --csv " +
                                               out.string() + " > " + out.string());
  EXPECT_EQ(same_file.exit_status, 2) << same_file.err;
  EXPECT_TRUE(Contains(same_file.err, "both want stdout")) << same_file.err;

  // Its twin /dev/stderr onto a file would replace the file the messages go to.
  const fs::path err = dir / "err.txt";
  const CommandResult onto_stderr =
      RunCliScript("exec $B simulate " + kStandard + " --csv /dev/stderr 2>" + err.string());
  EXPECT_EQ(onto_stderr.exit_status, 2);
  EXPECT_TRUE(Contains(Contents(err), "--csv /dev/stderr: is the command's stderr"))
      << Contents(err);

  const CommandResult csv = RunCli("simulate " + kStandard + " --csv /dev/stdout");
  EXPECT_EQ(csv.exit_status, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("t_s,x_m,", 0), 0u) << csv.out.substr(0, 100);
  EXPECT_FALSE(Contains(csv.out, "went out"));
  EXPECT_TRUE(Contains(csv.err, "went out")) << csv.err;
}

// 3. Threads the system will not start (a memory limit leaves room for a few stacks) are not a
// crash: the samples are flown on those that started, the same results, and the words say so.
TEST(HostileSweep, ThreadsThatCannotStartAreFewerThreadsNotACrash) {
  SKIP_UNDER_ADDRESS_SANITIZER();
  const std::string command =
      "dispersion " + kCalmDispersion + " --set dispersion.samples=200 --quiet --json --threads ";
  const CommandResult one = RunCli(command + "1");
  ASSERT_EQ(one.exit_status, 0) << one.err;
  // 64 stacks of 8 MiB do not fit in 400 MB of address space beside the program.
  const CommandResult limited = RunCliScript("ulimit -v 400000; exec $B " + command + "64");
  ASSERT_EQ(limited.exit_status, 0) << limited.err;
  const nlohmann::json a = nlohmann::json::parse(one.out);
  const nlohmann::json b = nlohmann::json::parse(limited.out);
  // How many stacks fit depends on the machine's memory layout (its libraries, glibc's arenas),
  // not on its speed or load; where even 64 fit, there is nothing to test.
  if (b.at("threads_refused").get<int>() == 0) GTEST_SKIP() << "64 threads fit in 400 MB here";
  EXPECT_EQ(b.at("threads").get<int>() + b.at("threads_refused").get<int>(), 64);
  for (const char* key : {"mean_return_point", "covariance", "rms_miss", "catch_probability"}) {
    EXPECT_EQ(a.at(key), b.at(key)) << key;
  }
  const CommandResult words =
      RunCliScript("ulimit -v 400000; exec $B dispersion " + kCalmDispersion +
                   " --set dispersion.samples=200 --quiet --threads 64");
  EXPECT_EQ(words.exit_status, 0) << words.err;
  EXPECT_TRUE(Contains(words.out, "more would not start: a memory or process limit"))
      << words.out.substr(0, 300);
}

// 4. A flight keeps only what its outputs need: an hour of samples every 0.36 ms (3.1 GB when
// every sample was kept) flies in a few megabytes when no output asks for them, and is refused
// before flying, naming the keys, when one does.
TEST(HostileSweep, AFlightKeepsOnlyWhatItsOutputsNeed) {
  const std::string hour = "simulate " + kStandard +
                           " --set simulation.max_time=3600 --set simulation.output_interval="
                           "0.00036 --set environment.gravity=0 --quiet";
  const fs::path dir = testing::FreshTestDirectory("hostile_memory");
  const CommandResult refused = RunCli(hour + " --csv " + (dir / "hour.csv").string());
  EXPECT_EQ(refused.exit_status, 2) << refused.err;
  EXPECT_TRUE(Contains(refused.err,
                       "simulation.max_time = 3600 s over "
                       "simulation.output_interval = 0.00036 s"))
      << refused.err;
  EXPECT_TRUE(Contains(refused.err, "at most 1000000")) << refused.err;
  EXPECT_TRUE(refused.out.empty()) << "refused before flying";
  EXPECT_TRUE(EntriesIn(dir).empty());
  if (kAddressSanitizer) return;
  // 300 MB of address space: the program and its libraries, and no room for the samples.
  const CommandResult summary = RunCliScript("ulimit -v 300000; exec $B " + hour);
  EXPECT_EQ(summary.exit_status, 0) << summary.err;
  EXPECT_TRUE(Contains(summary.out, "still flying at the time limit of 3600.00 s")) << summary.out;
}

// 4. Out of memory all the same: a message that names what takes memory, exit 2, no file.
TEST(HostileSweep, OutOfMemoryNamesTheKeysThatTakeIt) {
  SKIP_UNDER_ADDRESS_SANITIZER();
  const fs::path dir = testing::FreshTestDirectory("hostile_out_of_memory");
  // A million samples (144 MB, and as much again while the vector grows) in 300 MB.
  const CommandResult r =
      RunCliScript("ulimit -v 300000; exec $B simulate " + kStandard +
                   " --set simulation.max_time=999 --set simulation.output_interval=0.001 --set "
                   "environment.gravity=0 --quiet --csv " +
                   (dir / "big.csv").string());
  // Whether 300 MB are too few depends on the memory layout (as above), not on speed or load.
  if (r.exit_status == 0) GTEST_SKIP() << "a million samples fit in 300 MB here";
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "out of memory")) << r.err;
  EXPECT_TRUE(Contains(r.err, "simulation.output_interval")) << r.err;
  EXPECT_TRUE(EntriesIn(dir).empty()) << "nothing half-written";
}

// 5. A file-size limit (ulimit -f) is a write error, not SIGXFSZ: the message, exit 2, and no
// temporary file or picture directory left behind.
TEST(HostileSweep, AFileSizeLimitIsAWriteErrorAndLeavesNothing) {
  const fs::path dir = testing::FreshTestDirectory("hostile_file_size");
  const fs::path tmp = testing::FreshTestDirectory("hostile_file_size_tmp");
  const CommandResult csv = RunCliScript("ulimit -f 10; exec $B simulate " + kStandard + " --csv " +
                                         (dir / "big.csv").string());
  EXPECT_EQ(csv.exit_status, 2) << csv.err;
  EXPECT_TRUE(Contains(csv.err, "--csv " + (dir / "big.csv").string())) << csv.err;
  EXPECT_TRUE(Contains(csv.err, "File too large")) << csv.err;
  EXPECT_TRUE(EntriesIn(dir).empty());
  // The picture's data and script go to $TMPDIR first; gnuplot's output is the limit's too.
  const CommandResult plot =
      RunCliScript("ulimit -f 10; TMPDIR=" + tmp.string() + " exec $B simulate " + kStandard +
                   " --set simulation.output_interval=0.0005 --plot-interval 0 --plot " +
                   (dir / "big.svg").string());
  EXPECT_EQ(plot.exit_status, 2) << plot.err;
  EXPECT_TRUE(Contains(plot.err, "File too large")) << plot.err;
  EXPECT_TRUE(EntriesIn(tmp).empty()) << "a boomerang-plot.* directory was left";
  EXPECT_TRUE(EntriesIn(dir).empty());
}

// 5. The soft CPU-time limit (SIGXCPU) stops the work as Ctrl-C does: the best throw so far is
// printed, exit 1. (The hard limit is SIGKILL, which nothing outlives.)
TEST(HostileSweep, TheCpuTimeLimitKeepsTheWorkSoFar) {
  const CommandResult r = RunCliScript(
      "ulimit -S -t 1; exec $B optimize " + ProblemPath("paper_calm.toml") +
      " --json --quiet --set optimize.max_time_s=86400 --set optimize.max_evaluations=100000000 "
      "--set optimize.global_stage_tolerance=1e-8 --set optimize.tolerance=1e-9");
  EXPECT_EQ(r.exit_status, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, "CPU-time limit")) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("termination").at("type"), "interrupted");
}

// 6. No usable sample is no answer: the figures that need one are null, and the exit status 1.
TEST(HostileSweep, ADispersionWithNoUsableSampleSaysItsFiguresAreUnknown) {
  const CommandResult r =
      RunCli("dispersion " + kCalmDispersion + " --json --quiet --set simulation.max_steps=1");
  EXPECT_EQ(r.exit_status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("samples").at("used"), 0);
  for (const char* key : {"mean_return_point", "covariance", "rms_miss", "ellipses"}) {
    EXPECT_TRUE(j.at(key).is_null()) << key << " = " << j.at(key);
  }
  const CommandResult words =
      RunCli("dispersion " + kCalmDispersion + " --quiet --set simulation.max_steps=1");
  EXPECT_EQ(words.exit_status, 1);
  EXPECT_TRUE(Contains(words.out, "No answer: none of the 1000 flights could be flown to its end"))
      << words.out;
  EXPECT_TRUE(Contains(words.out, "RMS miss unknown")) << words.out;
}

// 7. A file that bears the output's temporary name, here the very problem file, is not touched.
TEST(HostileSweep, AnInputUnderTheTemporaryNameIsNotTouched) {
  const fs::path dir = testing::FreshTestDirectory("hostile_temporary_name");
  // $$ is the shell's process id, and exec keeps it for boomerang.
  const CommandResult r =
      RunCliScript("cd " + dir.string() + " && cp " + kStandard +
                   " .x.csv.tmp-$$ && exec $B simulate .x.csv.tmp-$$ --csv x.csv --quiet");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  std::vector<std::string> names = EntriesIn(dir);
  ASSERT_EQ(names.size(), 2u) << "the input and the CSV, nothing else";
  for (const std::string& name : names) {
    if (name == "x.csv") continue;
    EXPECT_EQ(Contents(dir / name), Contents(kStandard)) << "the input changed";
  }
}

// 9. Control characters from the user are shown in messages, not sent to the terminal.
TEST(HostileSweep, ControlCharactersInMessagesAreShownNotObeyed) {
  const fs::path dir = testing::FreshTestDirectory("hostile_escape");
  const fs::path file = dir / "e.toml";
  std::ofstream(file) << "\"\\u001b[2J\" = 1\n";
  const CommandResult key = RunCli("simulate " + file.string());
  EXPECT_EQ(key.exit_status, 2);
  EXPECT_TRUE(Contains(key.err, "\\x1B[2J")) << key.err;
  EXPECT_FALSE(Contains(key.err, "\x1b")) << "a raw ESC reached stderr";
  const CommandResult set =
      RunCli("simulate " + kStandard + " --set \"$(printf 'throw.sp\\033[2Jeed=3')\"");
  EXPECT_EQ(set.exit_status, 2);
  EXPECT_FALSE(Contains(set.err, "\x1b")) << set.err;
  EXPECT_TRUE(Contains(set.err, "\\x1B")) << set.err;
  // The words on stdout quote the problem's name, its file's name.
  const fs::path named = dir / "a\x1b[31mred.toml";
  fs::copy_file(kStandard, named);
  const CommandResult words = RunCli("simulate '" + named.string() + "'");
  EXPECT_EQ(words.exit_status, 0) << words.err;
  EXPECT_TRUE(Contains(words.out, "a\\x1B[31mred: two-wing boomerang")) << words.out;
  EXPECT_FALSE(Contains(words.out, "\x1b"));
}

// 10. An empty output path, as from an unset shell variable, is refused, not ignored.
TEST(HostileSweep, AnEmptyOutputPathIsRefused) {
  for (const std::string& command :
       {"simulate " + kStandard + " --csv ''", "simulate " + kStandard + " --plot ''",
        "optimize " + kStandard + " --report ''", "dispersion " + kCalmDispersion + " --csv ''",
        "family " + ProblemPath("paper_wind.toml") + " --plot ''"}) {
    const CommandResult r = RunCli(command);
    EXPECT_EQ(r.exit_status, 2) << command;
    EXPECT_TRUE(Contains(r.err, "is an empty path")) << command << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << command;
  }
}

// 11. A FIFO whose reader leaves early is a write error (EPIPE), not a death by SIGPIPE.
TEST(HostileSweep, AFifoWhoseReaderLeavesEarlyIsAWriteError) {
  const fs::path dir = testing::FreshTestDirectory("hostile_fifo_reader");
  const fs::path fifo = dir / "out.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // The CSV (a sample every ms: megabytes) cannot fit in the pipe while the reader reads 10 bytes.
  const CommandResult r =
      RunCliScript("head -c 10 " + fifo.string() + " >/dev/null & exec $B simulate " + kStandard +
                   " --quiet --set simulation.output_interval=0.001 --csv " + fifo.string());
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "--csv " + fifo.string() + ": cannot write: Broken pipe")) << r.err;
}

// 12. Ctrl-C while the problem file, a FIFO, waits for a writer: exit 1 (interrupted), not 2.
TEST(HostileSweep, CtrlCWhileWaitingForAFifoProblemFileExitsOne) {
  const fs::path dir = testing::FreshTestDirectory("hostile_fifo_input");
  const fs::path fifo = dir / "problem.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const testing::RunningCli running = testing::StartCli({"simulate", fifo.string()});
  // Blocked in open(): asleep inside a system call (nothing else at start-up sleeps).
  ASSERT_TRUE(testing::WaitUntilBlocked(running.pid));
  ASSERT_EQ(::kill(running.pid, SIGINT), 0);
  int wait_status = 0;
  const CommandResult r = testing::FinishCli(running, &wait_status);
  EXPECT_EQ(r.exit_status, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, "interrupted")) << r.err;
}

// 13. Values in range that cannot fly together are refused before flying, naming the key.
TEST(HostileSweep, ValuesInRangeThatCannotFlyAreRefused) {
  const CommandResult light =
      RunCli("simulate " + kStandard + " --set boomerang.areal_density=1e-300");
  EXPECT_EQ(light.exit_status, 2);
  EXPECT_TRUE(Contains(light.err, "boomerang.areal_density")) << light.err;
  const CommandResult inertia = RunCli("simulate " + kStandard +
                                       " --set 'boomerang.inertia_diagonal=[1e-300, 1e-300, "
                                       "1e-300]'");
  EXPECT_EQ(inertia.exit_status, 2);
  EXPECT_TRUE(Contains(inertia.err, "boomerang.inertia_diagonal")) << inertia.err;
  EXPECT_TRUE(inertia.out.empty());
  const CommandResult narrow = RunCli("optimize " + ProblemPath("paper_calm.toml") +
                                      " --set 'optimize.bounds.speed=[0, 5e-324]'");
  EXPECT_EQ(narrow.exit_status, 2);
  EXPECT_TRUE(Contains(narrow.err, "optimize.bounds.speed")) << narrow.err;
  EXPECT_TRUE(Contains(narrow.err, "narrower than the search can resolve")) << narrow.err;
}

// 13. A flight that the numerics end (here: the step budget) is reported, and exits 1.
TEST(HostileSweep, ASimulateFlightCutByTheNumericsExitsOne) {
  const CommandResult r = RunCli("simulate " + kStandard + " --set simulation.max_steps=10");
  EXPECT_EQ(r.exit_status, 1) << r.err;
  EXPECT_TRUE(Contains(r.out, "The simulation stopped")) << r.out;
}

// 13. An immutable output file (chattr +i) is refused before any work, not after the run.
TEST(HostileSweep, AnImmutableOutputIsRefusedBeforeAnyWork) {
  const fs::path dir = testing::FreshTestDirectory("hostile_immutable");
  const fs::path csv = dir / "kept.csv";
  std::ofstream(csv) << "old\n";
  if (std::system(("chattr +i " + csv.string() + " 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "chattr +i is not available here (not root, or the file system has no flags)";
  }
  const CommandResult r = RunCli("simulate " + kStandard + " --csv " + csv.string());
  std::system(("chattr -i " + csv.string()).c_str());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_TRUE(Contains(r.err, "is immutable (chattr +i)")) << r.err;
  EXPECT_TRUE(r.out.empty()) << "refused before flying";
  EXPECT_EQ(Contents(csv), "old\n");
}

// 14. The check for merge-conflict markers can fail: it finds one planted in a tree.
TEST(HostileSweep, TheMergeMarkerCheckFindsAPlantedMarker) {
  const fs::path dir = testing::FreshTestDirectory("hostile_merge_markers");
  const std::string check = testing::SourceDir() + "/tests/no_merge_conflict_markers.sh ";
  std::ofstream(dir / "clean.md") << "Title\n=======\n";
  EXPECT_EQ(std::system((check + dir.string() + " 2>/dev/null").c_str()), 0);
  std::ofstream(dir / "conflicted.md") << "a\n" << std::string(7, '<') << " HEAD\nb\n";
  EXPECT_NE(std::system((check + dir.string() + " 2>/dev/null").c_str()), 0);
}

}  // namespace
}  // namespace boomerang
