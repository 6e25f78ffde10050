// The round trip of one cache line between two CPUs: a thread pinned to each writes a counter
// the other waits for, ROUNDS times. On one core complex (shared L3) a round trip takes tens of
// nanoseconds; across complexes or sockets a few hundred. A virtual machine whose two vCPUs sit
// on different complexes of the host pays that for every line one thread writes and the other
// reads (docs/dem.md "Performance": why two threads of the silo can be slower than one).
//   core_to_core_latency [CPU_A CPU_B [ROUNDS]]      (default 0 1 200000)
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

alignas(64) std::atomic<long> counter{0};

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  const int a = argc > 1 ? std::atoi(argv[1]) : 0;
  const int b = argc > 2 ? std::atoi(argv[2]) : 1;
  const long rounds = argc > 3 ? std::atol(argv[3]) : 200000;
  if (a == b || rounds < 1) {
    // On one CPU each wait would last a scheduler time slice.
    std::fprintf(stderr, "usage: %s [CPU_A CPU_B [ROUNDS]]: two different CPUs, ROUNDS >= 1\n",
                 argv[0]);
    return 2;
  }
  bool pinned_b = true;
  std::thread other([&] {
    pinned_b = pin(b);
    for (long k = 0; k < rounds; ++k) {
      while (counter.load(std::memory_order_acquire) != 2 * k + 1) {
      }
      counter.store(2 * k + 2, std::memory_order_release);
    }
  });
  const bool pinned_a = pin(a);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < rounds; ++k) {
    counter.store(2 * k + 1, std::memory_order_release);
    while (counter.load(std::memory_order_acquire) != 2 * k + 2) {
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  other.join();
  if (!pinned_a || !pinned_b) {
    std::fprintf(stderr, "core_to_core_latency: cannot pin to CPUs %d and %d\n", a, b);
    return 2;
  }
  std::printf("CPUs %d <-> %d: cache-line round trip %.1f ns (%ld rounds)\n", a, b,
              std::chrono::duration<double, std::nano>(t1 - t0).count() / rounds, rounds);
  return 0;
}
