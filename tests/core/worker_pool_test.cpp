#include "auvplan/core/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

namespace auvplan {
namespace {

// Every index runs exactly once per run(), on the thread that owns its contiguous block,
// over many runs back to back (each run's writes are visible once run() returns).
TEST(WorkerPool, RunsEachIndexOnceInItsBlock) {
  for (const int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    const int n = 10;
    std::vector<int> count(n, 0);
    std::vector<std::thread::id> who(n);
    for (int run = 0; run < 500; ++run)
      pool.run(n, [&](int i) {
        ++count[static_cast<std::size_t>(i)];
        who[static_cast<std::size_t>(i)] = std::this_thread::get_id();
      });
    for (int i = 0; i < n; ++i) EXPECT_EQ(count[static_cast<std::size_t>(i)], 500);
    // Block t is [n t / T, n (t + 1) / T): indices of one block share a thread.
    for (int t = 0; t < threads; ++t)
      for (int i = n * t / threads + 1; i < n * (t + 1) / threads; ++i)
        EXPECT_EQ(who[static_cast<std::size_t>(i)], who[static_cast<std::size_t>(n * t / threads)]);
    if (threads > 1) {
      EXPECT_NE(who.front(), who.back());
    }
  }
}

TEST(WorkerPool, FewerJobsThanThreadsAndEmptyRuns) {
  WorkerPool pool(4);
  std::atomic<int> sum{0};
  pool.run(0, [&](int) { ++sum; });
  EXPECT_EQ(sum.load(), 0);
  pool.run(2, [&](int i) { sum += i + 1; });
  EXPECT_EQ(sum.load(), 3);
}

// A job's exception reaches the caller after every job has finished, and the pool still works.
TEST(WorkerPool, RethrowsTheFirstExceptionAfterAllJobs) {
  WorkerPool pool(2);
  std::atomic<int> done{0};
  EXPECT_THROW(pool.run(8,
                        [&](int i) {
                          ++done;
                          if (i == 6) throw std::runtime_error("job 6");
                        }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 8);
  std::vector<int> v(5, 0);
  pool.run(5, [&](int i) { v[static_cast<std::size_t>(i)] = i; });
  EXPECT_EQ(std::accumulate(v.begin(), v.end(), 0), 10);
}

}  // namespace
}  // namespace auvplan
