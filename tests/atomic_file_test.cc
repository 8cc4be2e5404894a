// Output files are written whole or not at all, even when the writer fails or the process is
// killed in the middle of writing.
#include "cli/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

// The process is killed (SIGTERM) half way through writing: in a child, so the test survives.
TEST(AtomicFile, AKillDuringTheWriteLeavesTheOldFileAndNoTemporary) {
  const FreshDirectory fresh("killed");
  const fs::path& dir = fresh.path();
  std::ofstream(dir / "a.csv") << "old\n";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::string error;
    WriteFileAtomically(
        dir / "a.csv",
        [](std::ostream& o) {
          o << "half of the new content" << std::flush;
          std::raise(SIGTERM);
        },
        &error);
    ::_exit(0);  // not reached: SIGTERM kills the child
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_EQ(Contents(dir / "a.csv"), "old\n");
  EXPECT_EQ(FilesIn(dir), 1) << "the temporary file must be removed by the signal handler";
}

TEST(AtomicFile, AnUnwritableDestinationIsAnErrorNamingIt) {
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(
      "/nonexistent-dir/a.csv", [](std::ostream& o) { o << "x"; }, &error));
  EXPECT_NE(error.find("/nonexistent-dir/a.csv"), std::string::npos) << error;
}

}  // namespace
}  // namespace boomerang::cli
