// Output files are written whole or not at all, even when the writer fails or the process is
// interrupted (once or twice) in the middle of writing.
#include "cli/atomic_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "cli/fd_output_buffer.h"
#include "cli/interrupt.h"

namespace boomerang::cli {
namespace {

namespace fs = std::filesystem;

// An empty directory of the test's own (the process id keeps parallel runs apart), removed at
// the end of the test so that repeated runs leave nothing behind.
class FreshDirectory {
 public:
  explicit FreshDirectory(const std::string& name)
      : path_(fs::path(::testing::TempDir()) /
              ("atomic_file_test_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  FreshDirectory(const FreshDirectory&) = delete;
  FreshDirectory& operator=(const FreshDirectory&) = delete;
  ~FreshDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string Contents(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int FilesIn(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    (void)entry;
    ++n;
  }
  return n;
}

TEST(AtomicFile, WritesTheWholeContent) {
  const FreshDirectory fresh("whole");
  const fs::path& dir = fresh.path();
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(
      dir / "a.csv", [](std::ostream& o) { o << "x,y\n1,2\n"; }, &error))
      << error;
  EXPECT_EQ(Contents(dir / "a.csv"), "x,y\n1,2\n");
  EXPECT_EQ(FilesIn(dir), 1) << "no temporary file left";
}

TEST(AtomicFile, AWriterThatFailsMidwayLeavesTheOldFileAndNoTemporary) {
  const FreshDirectory fresh("fails");
  const fs::path& dir = fresh.path();
  std::ofstream(dir / "a.csv") << "old\n";
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(
      dir / "a.csv",
      [](std::ostream& o) {
        o << "half of the new content";
        throw std::runtime_error("disk on fire");
      },
      &error));
  EXPECT_NE(error.find("disk on fire"), std::string::npos) << error;
  EXPECT_EQ(Contents(dir / "a.csv"), "old\n");
  EXPECT_EQ(FilesIn(dir), 1);
}

// Runs body in a forked child (the interrupt handlers and flag belong to the whole process) and
// returns its wait status; body's return value is the exit status.
int InChild(const std::function<int()>& body) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(body());
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

// A first SIGTERM half way through writing (the handlers of main installed): what is written is a
// finished result, and Ctrl-C keeps the work done so far, so the write is finished whole and the
// process lives on (issue 27: the finished CSV used to be thrown away).
TEST(AtomicFile, AFirstSignalDuringTheWriteLetsItFinishWhole) {
  const FreshDirectory fresh("interrupted");
  const fs::path& dir = fresh.path();
  std::ofstream(dir / "a.csv") << "old\n";
  const int status = InChild([&] {
    InstallInterruptHandlers();
    std::string error;
    const bool written = WriteFileAtomically(
        dir / "a.csv",
        [](std::ostream& o) {
          o << "half of the new content" << std::flush;
          std::raise(SIGTERM);
          o << " and the rest\n";
        },
        &error);
    return written && InterruptRequested() ? 0 : 1;
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the write was abandoned";
  EXPECT_EQ(Contents(dir / "a.csv"), "half of the new content and the rest\n");
  EXPECT_EQ(FilesIn(dir), 1) << "no temporary file may be left";
}

// A file that already bears the temporary name (here: the very input of the command, as in
// `simulate .x.csv.tmp-PID --csv x.csv`) is never removed or written: another name is taken.
TEST(AtomicFile, AFileUnderTheTemporaryNameIsNeverTouched) {
  const FreshDirectory fresh("squatted");
  const fs::path& dir = fresh.path();
  const fs::path squatter = TemporaryPathFor(dir / "x.csv");
  std::ofstream(squatter) << "an input\n";
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(
      dir / "x.csv", [](std::ostream& o) { o << "new\n"; }, &error))
      << error;
  EXPECT_EQ(Contents(dir / "x.csv"), "new\n");
  EXPECT_EQ(Contents(squatter), "an input\n");
  EXPECT_EQ(FilesIn(dir), 2) << "the output and the untouched file, nothing else";
  fs::path temporary;
  const int fd = CreateTemporaryFileFor(dir / "x.csv", 0600, &temporary);
  ASSERT_GE(fd, 0);
  ::close(fd);
  EXPECT_EQ(temporary, TemporaryPathFor(dir / "x.csv", 1));
  internal::RemoveTemporaryFileNow();  // the registered one: ours, not the squatter
  internal::ClearTemporaryFile();
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(Contents(squatter), "an input\n");
}

// A second signal during the write ends the process at once, by that signal, and the handler
// removes the temporary file first.
TEST(AtomicFile, ASecondSignalDuringTheWriteRemovesTheTemporaryAndEndsTheProcess) {
  const FreshDirectory fresh("killed");
  const fs::path& dir = fresh.path();
  std::ofstream(dir / "a.csv") << "old\n";
  const int status = InChild([&] {
    InstallInterruptHandlers();
    std::string error;
    WriteFileAtomically(
        dir / "a.csv",
        [](std::ostream& o) {
          o << "half of the new content" << std::flush;
          std::raise(SIGTERM);
          std::raise(SIGTERM);
        },
        &error);
    return 0;  // Not reached: the second SIGTERM ends the child.
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_EQ(Contents(dir / "a.csv"), "old\n");
  EXPECT_EQ(FilesIn(dir), 1) << "the temporary file must be removed by the signal handler";
}

// A write that starts after the first interrupt (the answer's files, once a search was stopped)
// is done in full; only a second signal would end it.
TEST(AtomicFile, AWriteStartedAfterAnInterruptIsDoneInFull) {
  const FreshDirectory fresh("after_interrupt");
  const fs::path& dir = fresh.path();
  const int status = InChild([&] {
    InstallInterruptHandlers();
    std::raise(SIGINT);
    std::string error;
    return WriteFileAtomically(
               dir / "a.csv", [](std::ostream& o) { o << "x,y\n1,2\n"; }, &error)
               ? 0
               : 1;
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(Contents(dir / "a.csv"), "x,y\n1,2\n");
  EXPECT_EQ(FilesIn(dir), 1);
}

// The errno of a failed write reaches the message: /dev/full is "No space left on device".
TEST(AtomicFile, TheBufferKeepsTheFirstErrorsErrno) {
  const int fd = ::open("/dev/full", O_WRONLY);
  ASSERT_GE(fd, 0);
  FdOutputBuffer buffer(fd, nullptr);
  std::ostream out(&buffer);
  out << std::string(200000, 'x');
  EXPECT_FALSE(buffer.Flush());
  EXPECT_EQ(buffer.error(), ENOSPC);
  EXPECT_FALSE(out.good()) << "the writer sees the failure and can stop";
  ::close(fd);
}

// A replaced file keeps its permission bits (the temporary file is created with the defaults).
TEST(AtomicFile, AReplacedFileKeepsItsPermissions) {
  const FreshDirectory fresh("permissions");
  const fs::path file = fresh.path() / "a.csv";
  std::ofstream(file) << "old\n";
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(
      file, [](std::ostream& o) { o << "new\n"; }, &error))
      << error;
  EXPECT_EQ(fs::status(file).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(Contents(file), "new\n");
}

TEST(AtomicFile, AnUnwritableDestinationIsAnErrorNamingIt) {
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(
      "/nonexistent-dir/a.csv", [](std::ostream& o) { o << "x"; }, &error));
  EXPECT_NE(error.find("/nonexistent-dir/a.csv"), std::string::npos) << error;
}

}  // namespace
}  // namespace boomerang::cli
