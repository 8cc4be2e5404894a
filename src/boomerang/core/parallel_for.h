// A minimal parallel loop on std::thread for the optimizer's starts and the dispersion's
// samples.
#ifndef BOOMERANG_CORE_PARALLEL_FOR_H_
#define BOOMERANG_CORE_PARALLEL_FOR_H_

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace boomerang::internal {

// Runs job(i) for i in [0, count) on up to `threads` threads (the caller's among them), handing
// out indices from an atomic counter. Each job must write only its own slot: then the results
// do not depend on the number of threads or on scheduling.
template <typename Job>
void RunParallel(int count, int threads, const Job& job) {
  std::atomic<int> next{0};
  const auto worker = [&]() {
    for (int i = next++; i < count; i = next++) job(i);
  };
  const int n = std::min(count, threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

}  // namespace boomerang::internal

#endif  // BOOMERANG_CORE_PARALLEL_FOR_H_
