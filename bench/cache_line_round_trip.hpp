// The round trip of one cache line between two CPUs: a thread pinned to each writes a counter
// the other waits for, `rounds` times. On one core complex (shared L3) a round trip takes tens
// of nanoseconds; across complexes or sockets a few hundred. A virtual machine whose two vCPUs
// sit on different complexes of the host pays that for every line one thread writes and the
// other reads, and the host may move them while the machine runs (docs/dem.md "Performance":
// why two threads of the silo can be slower than one). Both sides run on threads of their own,
// so the caller's affinity is left as it was.
#pragma once

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

namespace anomdiff::bench {

// Nanoseconds a round trip between CPUs a and b (a != b, rounds >= 1), or nothing when a thread
// cannot be pinned to one of them.
[[nodiscard]] inline std::optional<double> cache_line_round_trip_ns(int a, int b, long rounds) {
  auto pin = [](int cpu) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
  };
  alignas(64) std::atomic<long> counter{0};
  std::atomic<int> ready{0};
  bool pinned_a = false, pinned_b = false;
  std::thread other([&] {
    pinned_b = pin(b);
    ready.fetch_add(1);
    while (ready.load() < 2) {
    }
    for (long k = 0; pinned_b && k < rounds; ++k) {
      long seen = 0;
      while ((seen = counter.load(std::memory_order_acquire)) != 2 * k + 1 && seen != -1) {
      }
      if (seen == -1) return;
      counter.store(2 * k + 2, std::memory_order_release);
    }
  });
  double ns = 0.0;
  std::thread first([&] {
    pinned_a = pin(a);
    ready.fetch_add(1);
    while (ready.load() < 2) {
    }
    if (!pinned_a || !pinned_b) {
      counter.store(-1);  // nobody waits for a side that could not be pinned
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < rounds; ++k) {
      counter.store(2 * k + 1, std::memory_order_release);
      while (counter.load(std::memory_order_acquire) != 2 * k + 2) {
      }
    }
    ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
         static_cast<double>(rounds);
  });
  first.join();
  other.join();
  if (!pinned_a || !pinned_b) return std::nullopt;
  return ns;
}

}  // namespace anomdiff::bench
