// The worker pool: every index once, the same chunks for the same sizes,
// a delayed thread's blocks done by the others, exceptions passed back, and
// many runs in a row.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "quadrotor_sim/core/runtime/worker_pool.hpp"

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
  // Runs of 2 items end before the workers have woken, most of the time:
  // the caller leaves them out, and a late worker must not join a run that
  // is over or count itself in the next.
  qs::WorkerPool pool(3);
  for (int run = 0; run < 20000; ++run) {
    const int n = run % 2 == 0 ? 2 : 30;
    std::atomic<int> in_run{0};
    pool.run(n, [&](int b, int e) { in_run += e - b; });
    ASSERT_EQ(in_run.load(), n) << "run " << run;
  }
}

TEST(WorkerPool, TheBlocksADelayedThreadHasNotTakenAreDoneByTheOthers) {
  // The thread that takes index 0 stops there until every other index is
  // done: only if the other thread takes the rest of its chunk too (blocks
  // of one here) can that happen. With one chunk per thread, fixed, it
  // waited out its 5 s.
  qs::WorkerPool pool(2);
  const int n = 2 * qs::WorkerPool::kBlocksPerChunk;
  std::vector<std::atomic<int>> hits(n);
  std::atomic<int> others{0};
  bool waited_out = false;
  pool.run(n, [&](int b, int e) {
    if (b == 0) {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (others.load() < n - 1 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
      waited_out = others.load() < n - 1;
    }
    for (int i = b; i < e; ++i) {
      ++hits[i];
      if (i != 0) ++others;
    }
  });
  EXPECT_FALSE(waited_out);
  for (int i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << "index " << i;
}

TEST(WorkerPool, AnExceptionInABlockReachesTheCallerAfterAllBlocksEnd) {
  // 9 over 3 threads: chunks of 3, each handed out in blocks of one.
  qs::WorkerPool pool(3);
  std::atomic<int> done{0};
  EXPECT_THROW(pool.run(9,
                        [&](int b, int e) {
                          if (b == 3) throw std::runtime_error("block four");
                          done += e - b;
                        }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 8);
  // And the pool still works.
  std::atomic<int> after{0};
  pool.run(9, [&](int b, int e) { after += e - b; });
  EXPECT_EQ(after.load(), 9);
}
