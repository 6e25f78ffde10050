// A team of threads that run one body together, each with an index of its own, and meet at
// barriers inside it: the shape of an OpenMP parallel region, with waits that spin a little
// before they block.
//
// Why not an OpenMP region: the silo's step on two threads is ~45 us and waits three times
// (its start, the barrier between the pair pass and the sums, its end). Under
// OMP_WAIT_POLICY=PASSIVE an OpenMP thread that waits sleeps at once, and a sleeping thread on
// this project's virtual machines runs again ~10 us after it is woken (bench/wake_latency), so
// the second thread gained 1.2-1.3x there. Here a waiting thread spins (pause instructions
// for ~6 us, then yielding its CPU between looks for up to ~100 us, as GOMP's default policy
// and MPI libraries spin) before it blocks: steps called back to back never sleep, and a
// thread left waiting longer (its caller writing output, building a list) blocks and costs
// nothing.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

namespace anomdiff::core {

class ThreadTeam {
 public:
  // `threads` in all, the calling thread included (threads - 1 workers are started).
  explicit ThreadTeam(int threads);
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;
  ~ThreadTeam();

  [[nodiscard]] std::size_t threads() const noexcept { return workers_.size() + 1; }

  // Calls body(t) once on each thread t of the team (t = 0 is the caller) and returns when
  // every call has returned. The body must not throw (the program terminates) and must not
  // call run() on the same team; every thread must call barrier() equally often. The body is
  // called through a pointer, not copied (a step's loop calls this thousands of times a second).
  template <class Body>
  void run(const Body& body) {
    run_erased(&body,
               [](const void* b, std::size_t t) noexcept { (*static_cast<const Body*>(b))(t); });
  }
  // Within run(): returns once every thread of the team has called it.
  void barrier() noexcept;
  // run() with [0, n) split into threads() contiguous ranges, as OpenMP's static schedule splits
  // it: body(begin, end, t) on thread t (an empty range where n < threads()).
  template <class Body>
  void for_each_range(std::size_t n, const Body& body) {
    const std::size_t k = threads();
    run([&](std::size_t t) { body(n * t / k, n * (t + 1) / k, t); });
  }

 private:
  using Call = void (*)(const void* body, std::size_t t) noexcept;
  void run_erased(const void* body, Call call);
  void work(std::size_t t) noexcept;

  std::vector<std::thread> workers_;
  const void* body_ = nullptr;  // the current run's body and how to call it
  Call call_ = nullptr;
  std::atomic<std::uint32_t> job_{0};       // incremented for each run() and for the stop
  std::atomic<std::uint32_t> running_{0};   // workers still in the current run's body
  std::atomic<std::uint32_t> done_{0};      // incremented when the last worker leaves it
  std::atomic<std::uint32_t> arrived_{0};   // threads at the current barrier
  std::atomic<std::uint32_t> passed_{0};    // incremented when the last one arrives
  std::atomic<std::uint32_t> sleepers_{0};  // threads blocked on one of the counters
  std::atomic<bool> stop_{false};
};

// The calling thread's team of `threads` threads, made on first use and made anew when the
// count changes (or in the child of a fork(), which has none of its parent's threads).
[[nodiscard]] ThreadTeam& thread_team(int threads);

}  // namespace anomdiff::core
