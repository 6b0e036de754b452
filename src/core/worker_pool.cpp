#include "quadrotor_sim/core/worker_pool.hpp"

#include <algorithm>
#include <chrono>

namespace quadrotor_sim {
namespace {

using Clock = std::chrono::steady_clock;

// How a waiting thread waits: it spins, polling, for up to a budget of
// wall time, and only then sleeps. Waking a sleeping thread costs tens of
// microseconds on a virtual machine, as much as a step of a few hundred
// vehicles: with a fixed 2000 spins (about 50 us) both threads of a 2-core
// swarm went to sleep more than a thousand times a second each (perf and
// /proc: voluntary switches), and each ran at about half a core. It does
// not yield while it spins: on a core another process keeps busy, a yield
// hands it the rest of a time slice, longer than a step.
constexpr int kSpinsPerClockRead = 64;
// The caller's wait for the workers' chunks, which take about as long as
// its own: their end is near.
constexpr std::chrono::microseconds kCallerBudget{2000};
// A worker's wait for the next run: what comes between two runs is the
// caller's own work (publishing, pacing). The budget halves each time it
// ran out (a paced loop sleeping between steps: do not spin through every
// pause) and doubles each time a run came within it, between these bounds.
constexpr std::chrono::microseconds kWorkerBudgetMin{50}, kWorkerBudgetMax{1000};

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Polls ready() until true or the budget is spent; returns ready().
template <typename Ready>
bool poll(const Ready& ready, Clock::duration budget) {
  const Clock::time_point end = Clock::now() + budget;
  do {
    for (int i = 0; i < kSpinsPerClockRead; ++i) {
      if (ready()) return true;
      relax();
    }
  } while (Clock::now() < end);
  return ready();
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
  // Wait for the workers: poll first, then sleep.
  if (!poll([this] { return pending_.load(std::memory_order_acquire) == 0; }, kCallerBudget)) {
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
  Clock::duration budget = kWorkerBudgetMax;
  for (;;) {
    // Wait for a new generation: poll first, then sleep.
    long g = seen;
    const bool came = poll(
        [&] {
          g = generation_.load(std::memory_order_acquire);
          return g != seen;
        },
        budget);
    budget = came ? std::min<Clock::duration>(2 * budget, kWorkerBudgetMax)
                  : std::max<Clock::duration>(budget / 2, kWorkerBudgetMin);
    if (!came) {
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
