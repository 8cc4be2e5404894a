// The numerical kernels on their own, each against what its method promises: Gauss-Legendre's
// exactness to degree 2n - 1, the bracketed root finder's bracket and tolerance, the step-size
// controller's asymptotic rule and its limits, and the parallel loop's every-index-once.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "boomerang/core/gauss_legendre.h"
#include "boomerang/core/parallel_for.h"
#include "boomerang/core/root_finding.h"
#include "boomerang/ode/dormand_prince5.h"

namespace boomerang {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// n points integrate x^k over [-1, 1] exactly (2/(k+1) for even k, 0 for odd) for k <= 2n - 1,
// to rounding: the sum of n terms each below 2 carries at most about n ulps of 2. Degree 2n is
// not exact: the error is the known remainder, far above rounding.
TEST(GaussLegendre, IsExactToDegreeTwoNMinusOne) {
  for (int n : {1, 2, 3, 5, 8, 16, 64}) {
    const QuadratureRule rule = GaussLegendreRule(n);
    ASSERT_EQ(rule.nodes.size(), static_cast<size_t>(n));
    double weights = 0.0;
    for (int i = 0; i < n; ++i) {
      EXPECT_GT(rule.weights[i], 0.0);
      EXPECT_GT(rule.nodes[i], -1.0);
      EXPECT_LT(rule.nodes[i], 1.0);
      if (i > 0) {
        EXPECT_GT(rule.nodes[i], rule.nodes[i - 1]);
      }
      weights += rule.weights[i];
    }
    // Each weight comes from the Legendre recurrence's n steps, forward-stable on [-1, 1] with
    // about an ulp each (so ~n eps relative), and the n-term sum rounds by n eps more: 4 n eps.
    EXPECT_NEAR(weights, 2.0, 4.0 * n * kEpsilon);
    for (int k = 0; k <= 2 * n; ++k) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], k);
      const double exact = k % 2 == 0 ? 2.0 / (k + 1) : 0.0;
      if (k <= 2 * n - 1) {
        // Exact in exact arithmetic; the weights' ~n eps and the powers' and the sum's n eps
        // each, on |x^k| <= 1 and weights summing to 2: 8 n eps.
        EXPECT_NEAR(sum, exact, 8.0 * n * kEpsilon) << "n " << n << ", degree " << k;
      } else {
        // The remainder of x^(2n): 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^3) * (2n)!, i.e.
        // 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^2).
        double remainder = std::pow(2.0, 2 * n + 1) / (2 * n + 1);
        for (int j = 1; j <= n; ++j) remainder *= static_cast<double>(j) * j / ((n + j) * (n + j));
        EXPECT_NEAR(exact - sum, remainder, 1e-10 * remainder + 8.0 * n * kEpsilon) << "n " << n;
      }
    }
  }
  EXPECT_THROW(GaussLegendreRule(0), std::invalid_argument);
  EXPECT_THROW(GaussLegendreRule(257), std::invalid_argument);
}

// The root stays in the bracket and is found to the tolerance asked, on a smooth function, a
// steep one and one whose root sits at an end.
TEST(BracketedRoot, StaysInTheBracketAndMeetsTheTolerance) {
  const auto cubic = [](double t) { return (t - 0.3) * (t * t + 1.0); };
  const double t = FindBracketedRoot(cubic, 0.0, 1.0, cubic(0.0), cubic(1.0), 1e-14);
  EXPECT_NEAR(t, 0.3, 1e-13);
  const auto steep = [](double x) { return std::tanh(50.0 * (x - 0.71)); };
  const double s = FindBracketedRoot(steep, 0.0, 1.0, steep(0.0), steep(1.0), 1e-12);
  EXPECT_GE(s, 0.0);
  EXPECT_LE(s, 1.0);
  // The computed tanh changes sign at the double nearest 0.71 (within 6e-17), inside a last
  // bracket no wider than the 1e-12 asked, one of whose ends is returned: 1e-11 keeps a factor ten.
  EXPECT_NEAR(s, 0.71, 1e-11);
  const auto at_end = [](double x) { return x - 1.0; };
  EXPECT_EQ(FindBracketedRoot(at_end, 0.0, 1.0, -1.0, 0.0, 1e-12), 1.0);
  // A function that changes sign without a root (a jump): the bracket shrinks onto the jump,
  // and the end returned is within the 1e-9 width asked of it.
  const auto jump = [](double x) { return x < 0.4 ? -1.0 : 1.0; };
  EXPECT_NEAR(FindBracketedRoot(jump, 0.0, 1.0, -1.0, 1.0, 1e-9), 0.4, 1e-9);
}

// h err^(-1/5) with safety 0.9, clamped to [0.2, 5] times h, no growth right after a rejection,
// a fifth on a non-finite error.
TEST(StepSizeController, FollowsTheFifthRootRuleWithinItsLimits) {
  StepSizeController c;
  EXPECT_DOUBLE_EQ(c.Next(1.0, 0.5, true), 0.9 * std::pow(0.5, -0.2));
  EXPECT_DOUBLE_EQ(c.Next(1.0, 1e-12, true), 5.0);  // at most fivefold
  EXPECT_DOUBLE_EQ(c.Next(1.0, 0.0, true), 5.0);
  EXPECT_DOUBLE_EQ(c.Next(1.0, 1e6, false), 0.2);  // at least a fifth
  // Right after a rejection a good error may not grow the step...
  EXPECT_DOUBLE_EQ(c.Next(1.0, 1e-6, true), 1.0);
  // ...but the next acceptance may.
  EXPECT_DOUBLE_EQ(c.Next(1.0, 1e-6, true), 5.0);
  EXPECT_DOUBLE_EQ(c.Next(2.0, std::numeric_limits<double>::quiet_NaN(), false), 0.4);
  EXPECT_DOUBLE_EQ(c.Next(1.0, 0.01, true), 1.0) << "no growth right after a non-finite error";
}

// Every index runs exactly once, whatever the thread count, and a job sees only its own slot.
TEST(ParallelLoop, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    for (int count : {0, 1, 7, 1000}) {
      std::vector<std::atomic<int>> runs(static_cast<size_t>(count));
      const int refused =
          internal::RunParallel(count, threads, [&](int i) { runs[static_cast<size_t>(i)]++; });
      EXPECT_EQ(refused, 0) << "no limit here refuses a thread";
      for (int i = 0; i < count; ++i) EXPECT_EQ(runs[static_cast<size_t>(i)].load(), 1);
    }
  }
}

// A job that throws (bad_alloc on a worker under a memory limit) reaches the caller as that
// exception once every thread has been joined; before, the thread's uncaught exception ended the
// process (exit 134, issue 27).
TEST(ParallelLoop, AJobsExceptionReachesTheCallerAfterEveryThreadStopped) {
  std::atomic<int> started{0};
  EXPECT_THROW(static_cast<void>(internal::RunParallel(1000, 4,
                                                       [&](int i) {
                                                         ++started;
                                                         if (i == 3) {
                                                           throw std::runtime_error("job 3");
                                                         }
                                                       })),
               std::runtime_error);
  EXPECT_GE(started.load(), 4);  // 0 to 3 at least; how many more ran depends on the scheduling
}

}  // namespace
}  // namespace boomerang
