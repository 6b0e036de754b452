// A fixed pool of worker threads for step-synchronous work (no ROS): each
// run() splits [0, n) into one contiguous chunk per thread, the caller
// taking the first, and returns when every chunk is done. The chunks are
// always the same for the same n and pool size, and each index is touched
// by one thread, so work whose items are independent gives the same bits
// whatever the thread count.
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

  /// fn(begin, end) on each chunk of [0, n); rethrows the first exception
  /// a chunk threw, after every chunk has ended.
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

  /// The machine's cores (at least 1).
  static int hardware_threads();

 private:
  void work(int w);
  void run_chunk(int w);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  std::atomic<long> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  std::atomic<int> sleepers_{0};          ///< workers asleep on start_cv_
  std::atomic<bool> caller_sleeps_{false};  ///< run() asleep on done_cv_
  int n_ = 0;
  const std::function<void(int, int)>* fn_ = nullptr;
  std::exception_ptr error_;
};

}  // namespace quadrotor_sim
