#include "quadrotor_sim/core/runtime/worker_pool.hpp"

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

WorkerPool::WorkerPool(int threads) : cursors_(std::max(1, threads)), slots_(std::max(1, threads)) {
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

bool WorkerPool::take(int c, int& begin, int& end) {
  Cursor& cursor = cursors_[c];
  // Cheap look first: a chunk that is done costs no atomic add.
  if (cursor.next.load(std::memory_order_relaxed) >= cursor.end) return false;
  begin = cursor.next.fetch_add(cursor.block, std::memory_order_relaxed);
  if (begin >= cursor.end) return false;
  end = std::min(begin + cursor.block, cursor.end);
  return true;
}

bool WorkerPool::settle(int w, long value) {
  // Both values of run g (2g and 2g + 1) are above all of earlier runs'.
  long slot = slots_[w].load();
  while (slot < value - value % 2) {
    if (slots_[w].compare_exchange_weak(slot, value)) return true;
  }
  return false;
}

void WorkerPool::run_blocks(int w) {
  const int threads = size();
  for (int k = 0; k < threads; ++k) {
    const int c = (w + k) % threads;  // its own chunk first, then the next ones
    int begin = 0, end = 0;
    while (take(c, begin, end)) {
      try {
        (*fn_)(begin, end);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
  }
}

void WorkerPool::run(int n, const std::function<void(int, int)>& fn) {
  if (workers_.empty() || n <= 1) {
    if (n > 0) fn(0, n);
    return;
  }
  fn_ = &fn;
  error_ = nullptr;
  // The chunks and their blocks, stored before the new generation is
  // (which publishes them to the workers).
  for (int c = 0; c < size(); ++c) {
    int begin = 0, end = 0;
    chunk(n, size(), c, begin, end);
    Cursor& cursor = cursors_[c];
    cursor.end = end;
    cursor.block = std::max(1, (end - begin + kBlocksPerChunk - 1) / kBlocksPerChunk);
    cursor.next.store(begin, std::memory_order_relaxed);
  }
  finished_.store(0, std::memory_order_relaxed);
  // The lock and the wake-up only for workers that went to sleep: the new
  // generation is stored before the sleepers are counted (both seq_cst), and
  // a worker counts itself before it looks at the generation, so one of the
  // two always sees the other.
  const long g = generation_.fetch_add(1) + 1;
  if (sleepers_.load() > 0) {
    { std::lock_guard<std::mutex> lock(mutex_); }
    start_cv_.notify_all();
  }
  run_blocks(0);
  // Every block is taken now. A worker that has not yet joined this run
  // (still waking, or its core busy with another process) is left out of
  // it, so that the caller waits only for the blocks under way: its slot
  // goes to "cancelled" unless the worker claimed it first.
  int joined = 0;
  for (int w = 1; w < size(); ++w) {
    if (!settle(w, 2 * g + 1)) ++joined;
  }
  // Wait for those that joined: poll first, then sleep.
  const auto all_done = [this, joined] { return finished_.load(std::memory_order_acquire) == joined; };
  if (!poll(all_done, kCallerBudget)) {
    std::unique_lock<std::mutex> lock(mutex_);
    caller_sleeps_.store(true);
    done_cv_.wait(lock, all_done);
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
    // Join run g unless the caller already did all of it and left this
    // thread out (a later run then has a newer generation).
    if (!settle(w, 2 * g)) continue;
    run_blocks(w);
    finished_.fetch_add(1);
    if (caller_sleeps_.load()) {
      { std::lock_guard<std::mutex> lock(mutex_); }
      done_cv_.notify_one();
    }
  }
}

}  // namespace quadrotor_sim
