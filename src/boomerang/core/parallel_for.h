// A minimal parallel loop on std::thread for the optimizer's starts and the dispersion's
// samples.
#ifndef BOOMERANG_CORE_PARALLEL_FOR_H_
#define BOOMERANG_CORE_PARALLEL_FOR_H_

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace boomerang::internal {

// Runs job(i) for i in [0, count) on up to `threads` threads (the caller's among them), handing
// out indices from an atomic counter. Each job must write only its own slot: then the results
// do not depend on the number of threads or on scheduling.
//
// A thread the system will not start (a memory or process limit: std::system_error, or no
// memory for its stack) is not an error: the loop runs on the threads it has, the caller's at
// least, and returns how many threads it could not start (0 when all started), so that the
// caller can say so. An exception a job
// throws is rethrown here once every thread has stopped (the first one; the other jobs still
// handed out are skipped).
template <typename Job>
[[nodiscard]] int RunParallel(int count, int threads, const Job& job) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&]() {
    try {
      for (int i = next++; i < count; i = next++) job(i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  const int n = std::max(1, std::min(count, threads));
  std::vector<std::thread> pool;
  try {
    pool.reserve(static_cast<std::size_t>(n - 1));
    for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  } catch (const std::system_error&) {
    // Fewer threads, not a crash: the ones started and this one share the work.
  } catch (const std::bad_alloc&) {
  }
  const int refused = n - 1 - static_cast<int>(pool.size());
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return refused;
}

}  // namespace boomerang::internal

#endif  // BOOMERANG_CORE_PARALLEL_FOR_H_
