// The parallel loop of the optimizer and the dispersion (core/parallel_for.h): every index once,
// and a job's exception rethrown to the caller after every thread stopped, never std::terminate.
#include "boomerang/core/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace boomerang::internal {
namespace {

TEST(RunParallel, RunsEveryIndexOnceAndReportsNoRefusedThread) {
  for (int threads : {1, 2, 7}) {
    std::vector<std::atomic<int>> runs(100);
    const int refused = RunParallel(100, threads, [&](int i) { ++runs[i]; });
    EXPECT_EQ(refused, 0) << threads;
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << threads;
  }
  EXPECT_EQ(RunParallel(0, 4, [](int) { FAIL() << "no index to run"; }), 0);
}

// A job that throws (bad_alloc on a worker under a memory limit) reaches the caller as that
// exception once RunParallel has joined every thread; before, the thread's uncaught exception
// ended the process (exit 134).
TEST(RunParallel, AJobsExceptionReachesTheCallerAfterEveryThreadStopped) {
  std::atomic<int> started{0};
  EXPECT_THROW(RunParallel(1000, 4,
                           [&](int i) {
                             ++started;
                             if (i == 3) throw std::runtime_error("job 3 failed");
                           }),
               std::runtime_error);
  EXPECT_GE(started.load(), 4);  // 0 to 3 at least; how many more ran depends on the scheduling
}

}  // namespace
}  // namespace boomerang::internal
