// The worker pool: every index once, the same chunks for the same sizes,
// exceptions passed back, and many runs in a row.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "quadrotor_sim/core/worker_pool.hpp"

namespace qs = quadrotor_sim;

TEST(WorkerPool, EveryIndexIsDoneOnceInContiguousChunksWhateverTheThreadCount) {
  for (const int threads : {1, 2, 3, 5}) {
    qs::WorkerPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (const int n : {0, 1, 2, 7, 1000}) {
      std::vector<int> hits(n, 0);
      pool.run(n, [&](int b, int e) {
        for (int i = b; i < e; ++i) ++hits[i];
      });
      for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i], 1) << threads << " threads, n " << n << ", i " << i;
    }
  }
  // The chunks: 7 over 3 threads as [0, 3), [3, 5), [5, 7).
  int b = 0, e = 0;
  qs::WorkerPool::chunk(7, 3, 0, b, e);
  EXPECT_EQ(b, 0);
  EXPECT_EQ(e, 3);
  qs::WorkerPool::chunk(7, 3, 2, b, e);
  EXPECT_EQ(b, 5);
  EXPECT_EQ(e, 7);
}

TEST(WorkerPool, ManyRunsInARowAddUp) {
  qs::WorkerPool pool(3);
  std::atomic<long> sum{0};
  for (int run = 0; run < 2000; ++run) {
    pool.run(30, [&](int b, int e) { sum += e - b; });
  }
  EXPECT_EQ(sum.load(), 2000L * 30);
}

TEST(WorkerPool, AnExceptionInAChunkReachesTheCallerAfterAllChunksEnd) {
  qs::WorkerPool pool(3);
  std::atomic<int> done{0};
  EXPECT_THROW(pool.run(9,
                        [&](int b, int) {
                          if (b == 3) throw std::runtime_error("chunk two");
                          ++done;
                        }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 2);
  // And the pool still works.
  std::atomic<int> after{0};
  pool.run(9, [&](int b, int e) { after += e - b; });
  EXPECT_EQ(after.load(), 9);
}
