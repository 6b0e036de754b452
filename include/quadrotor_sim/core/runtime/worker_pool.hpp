// A fixed pool of worker threads for step-synchronous work (no ROS): each
// run() hands out [0, n) in blocks and returns when every block is done.
// Each thread has a contiguous chunk of its own (the caller the first) and
// takes its blocks in order; a thread done with its chunk takes the blocks
// still left in the others', and the caller does not wait for a worker that
// had not started when the last block was taken. So a thread the machine
// delays (another process on its core) holds up a run by at most the block
// it is in, not by its whole chunk or its wake-up. Each
// index is done by exactly one thread, once, so work whose items are
// independent gives the same bits whatever the thread count and whoever
// did which block.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace quadrotor_sim {

class WorkerPool {
 public:
  /// `threads` >= 1 in all, the caller's included (1: no worker threads).
  explicit WorkerPool(int threads = 1);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// fn(begin, end) on blocks that cover [0, n) once; rethrows the first
  /// exception a block threw, after every block has ended.
  void run(int n, const std::function<void(int, int)>& fn);
  /// The same for any callable: called directly when one thread does it
  /// all, else handed to the threads by reference (no std::function
  /// holding a copy of it, which may allocate).
  template <typename F>
  void run(int n, const F& fn) {
    if (workers_.empty() || n <= 1) {
      if (n > 0) fn(0, n);
      return;
    }
    run(n, std::function<void(int, int)>(std::cref(fn)));
  }

  /// The chunk [begin, end) of thread `w` of `threads` over n items.
  static void chunk(int n, int threads, int w, int& begin, int& end);
  /// Blocks a chunk is handed out in: a delayed thread's chunk can be
  /// shared down to a quarter of it, at one atomic add per block.
  static constexpr int kBlocksPerChunk = 4;

  /// The machine's cores (at least 1).
  static int hardware_threads();

 private:
  void work(int w);
  /// Thread w's blocks: its own chunk's, then those left in the others'.
  void run_blocks(int w);
  /// Sets worker w's slot for run g to `value` (2g or 2g + 1) unless it is
  /// set for run g already; true if this call set it.
  bool settle(int w, long value);
  /// Takes the next block of chunk c; false when none is left.
  bool take(int c, int& begin, int& end);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  std::atomic<long> generation_{0};
  std::atomic<int> finished_{0};  ///< workers that joined this run and are done
  std::atomic<bool> stop_{false};
  std::atomic<int> sleepers_{0};          ///< workers asleep on start_cv_
  std::atomic<bool> caller_sleeps_{false};  ///< run() asleep on done_cv_
  /// Each chunk's next unclaimed index, on a cache line of its own (its
  /// owner adds to it at every block).
  struct alignas(64) Cursor {
    std::atomic<int> next{0};
    int end = 0;
    int block = 1;
  };
  std::vector<Cursor> cursors_;
  /// Per worker (index w >= 1), who settled its part in run g: 2g when the
  /// worker joined it, 2g + 1 when the caller, with every block taken, left
  /// it out. Exactly one of the two compare-and-swaps from below 2g wins.
  std::vector<std::atomic<long>> slots_;
  const std::function<void(int, int)>* fn_ = nullptr;
  std::exception_ptr error_;
};

}  // namespace quadrotor_sim
