// A small persistent pool of worker threads for the data-parallel loops of stats (parsing the
// rows of a trajectory file, the blocks of a likelihood, bootstrap refits). Threads are started
// once and reused, so a loop that runs thousands of times (a likelihood per Newton step) does not
// pay a thread start each time. Results stay independent of the thread count as long as callers
// give each index its own output and reduce the outputs in index order, as every caller does.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/thread_count.hpp"

namespace anomdiff::stats::detail {

class WorkerPool {
 public:
  // `threads` in all, the calling thread included (threads - 1 workers are started).
  explicit WorkerPool(int threads) {
    const int workers = std::max(1, threads) - 1;
    workers_.reserve(static_cast<std::size_t>(workers));
    for (int i = 0; i < workers; ++i) workers_.emplace_back([this] { work(); });
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }

  [[nodiscard]] int threads() const noexcept { return static_cast<int>(workers_.size()) + 1; }

  // Calls task(i) once for every i in [0, count), on the workers and the calling thread, and
  // returns when all have finished; the first exception thrown by a task is rethrown here.
  // Not re-entrant: a task must not call run() on the same pool.
  void run(std::size_t count, const std::function<void(std::size_t)>& task) {
    if (count == 0) return;
    if (workers_.empty() || count == 1) {
      for (std::size_t i = 0; i < count; ++i) task(i);
      return;
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      task_ = &task;
      count_ = count;
      next_.store(0);
      active_ = workers_.size();
      error_ = nullptr;
      ++generation_;
    }
    wake_.notify_all();
    drain(task);
    spin_until([this] { return active_.load() == 0; });
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return active_ == 0; });
    task_ = nullptr;
    if (error_) std::rethrow_exception(error_);
  }

 private:
  // Waits a little for `ready` before a caller blocks: a woken thread on a virtual machine's
  // idle vCPU starts tens of microseconds late, a sizeable part of a task of a millisecond
  // (a parse batch, a likelihood pass), and the loops call run() back to back.
  template <class Ready>
  static void spin_until(const Ready& ready) {
    constexpr int kSpins = 4096;  // ~100 us of pause instructions
    for (int i = 0; i < kSpins && !ready(); ++i) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
  }

  void drain(const std::function<void(std::size_t)>& task) {
    for (std::size_t i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
  }

  void work() {
    std::size_t seen = 0;
    for (;;) {
      const std::function<void(std::size_t)>* task = nullptr;
      spin_until([&] { return stop_.load() || generation_.load() != seen; });
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        task = task_;
      }
      drain(*task);
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        --active_;
      }
      done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_{0};
  // Written under mutex_; atomic so that the spins may read them without it.
  std::atomic<std::size_t> active_{0};
  std::atomic<std::size_t> generation_{0};
  std::exception_ptr error_;
  std::atomic<bool> stop_{false};
};

}  // namespace anomdiff::stats::detail
