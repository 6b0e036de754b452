#include "quadrotor_sim/core/worker_pool.hpp"

#include <algorithm>

namespace quadrotor_sim {
namespace {

// How long a waiting thread spins before it sleeps: a step of a large
// swarm takes microseconds, and waking a sleeping thread takes longer.
constexpr int kSpins = 2000;

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

}  // namespace

int WorkerPool::hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

void WorkerPool::chunk(int n, int threads, int w, int& begin, int& end) {
  // As even as whole items allow: the first n % threads chunks get one more.
  const int base = n / threads, extra = n % threads;
  begin = w * base + std::min(w, extra);
  end = begin + base + (w < extra ? 1 : 0);
}

WorkerPool::WorkerPool(int threads) {
  const int workers = std::max(1, threads) - 1;
  workers_.reserve(workers);
  for (int w = 1; w <= workers; ++w) workers_.emplace_back([this, w] { work(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_cv_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::run_chunk(int w) {
  int begin = 0, end = 0;
  chunk(n_, size(), w, begin, end);
  if (begin >= end) return;
  try {
    (*fn_)(begin, end);
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::current_exception();
  }
}

void WorkerPool::run(int n, const std::function<void(int, int)>& fn) {
  if (workers_.empty() || n <= 1) {
    if (n > 0) fn(0, n);
    return;
  }
  n_ = n;
  fn_ = &fn;
  error_ = nullptr;
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  // The lock and the wake-up only for workers that went to sleep: the new
  // generation is stored before the sleepers are counted (both seq_cst), and
  // a worker counts itself before it looks at the generation, so one of the
  // two always sees the other.
  generation_.fetch_add(1);
  if (sleepers_.load() > 0) {
    { std::lock_guard<std::mutex> lock(mutex_); }
    start_cv_.notify_all();
  }
  run_chunk(0);
  // Wait for the workers: spin first, then sleep.
  for (int i = 0; i < kSpins && pending_.load(std::memory_order_acquire) > 0; ++i) relax();
  if (pending_.load(std::memory_order_acquire) > 0) {
    std::unique_lock<std::mutex> lock(mutex_);
    caller_sleeps_.store(true);
    done_cv_.wait(lock, [this] { return pending_.load() == 0; });
    caller_sleeps_.store(false);
  }
  fn_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void WorkerPool::work(int w) {
  long seen = 0;
  for (;;) {
    // Wait for a new generation: spin first, then sleep.
    long g = generation_.load(std::memory_order_acquire);
    for (int i = 0; i < kSpins && g == seen; ++i) {
      relax();
      g = generation_.load(std::memory_order_acquire);
    }
    if (g == seen) {
      std::unique_lock<std::mutex> lock(mutex_);
      sleepers_.fetch_add(1);
      start_cv_.wait(lock, [&] { return generation_.load() != seen; });
      sleepers_.fetch_sub(1);
      g = generation_.load(std::memory_order_acquire);
    }
    seen = g;
    if (stop_.load(std::memory_order_acquire)) return;
    run_chunk(w);
    if (pending_.fetch_sub(1) == 1 && caller_sleeps_.load()) {
      { std::lock_guard<std::mutex> lock(mutex_); }
      done_cv_.notify_one();
    }
  }
}

}  // namespace quadrotor_sim
