// The time for a blocked thread to wake: two threads pinned to two CPUs hand a token back and
// forth through a mutex and a condition variable, ROUNDS times, each blocking while it waits
// (as OpenMP's threads do at a barrier under OMP_WAIT_POLICY=PASSIVE, and as a thread pool's
// workers do between tasks). Half a round trip is one hand-off: the waker's notify, the
// scheduler, and on a virtual machine the host waking the idle vCPU. Compare
// core_to_core_latency, the same hand-off by spinning (docs/dem.md, docs/stats.md "Time").
// With GAP_US, A works (spins) that long before each hand-off, so that B has slept that long:
// an idle vCPU may wake slower the longer it has been idle.
//   wake_latency [CPU_A CPU_B [ROUNDS [GAP_US]]]      (default 0 1 20000 0)
#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace {

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

std::mutex mutex;
std::condition_variable changed;
long token = 0;  // odd: B's turn, even: A's

void wait_for(long value) {
  std::unique_lock<std::mutex> lock(mutex);
  changed.wait(lock, [value] { return token == value; });
}

void pass(long value) {
  {
    const std::lock_guard<std::mutex> lock(mutex);
    token = value;
  }
  changed.notify_one();
}

}  // namespace

int main(int argc, char** argv) {
  const int a = argc > 1 ? std::atoi(argv[1]) : 0;
  const int b = argc > 2 ? std::atoi(argv[2]) : 1;
  const long rounds = argc > 3 ? std::atol(argv[3]) : 20000;
  const long gap_us = argc > 4 ? std::atol(argv[4]) : 0;
  if (a == b || rounds < 1 || gap_us < 0) {
    std::fprintf(stderr,
                 "usage: %s [CPU_A CPU_B [ROUNDS [GAP_US]]]: two different CPUs, ROUNDS >= 1, "
                 "GAP_US >= 0\n",
                 argv[0]);
    return 2;
  }
  using Clock = std::chrono::steady_clock;
  const auto gap = std::chrono::microseconds(gap_us);
  auto work = [&] {
    const auto until = Clock::now() + gap;
    while (Clock::now() < until) {
    }
  };
  bool pinned_b = true;
  std::thread other([&] {
    pinned_b = pin(b);
    for (long k = 0; k < rounds; ++k) {
      wait_for(2 * k + 1);
      pass(2 * k + 2);
    }
  });
  const bool pinned_a = pin(a);
  const auto t0 = Clock::now();
  for (long k = 0; k < rounds; ++k) {
    if (gap_us > 0) work();
    pass(2 * k + 1);
    wait_for(2 * k + 2);
  }
  const auto t1 = Clock::now();
  other.join();
  if (!pinned_a || !pinned_b) {
    std::fprintf(stderr, "wake_latency: cannot pin to CPUs %d and %d\n", a, b);
    return 2;
  }
  const double us =
      std::chrono::duration<double, std::micro>(t1 - t0).count() / static_cast<double>(rounds) -
      static_cast<double>(gap_us);
  std::printf(
      "CPUs %d <-> %d: blocking hand-off %.1f us (round trip %.1f us beyond a %ld us gap, "
      "%ld rounds)\n",
      a, b, us / 2.0, us, gap_us, rounds);
  return 0;
}
