// How many threads a computation that was asked for `requested` uses: the request when it is
// positive, else (0, "as many as the machine has") std::thread::hardware_concurrency(), and 1
// when that is unknown (it may return 0). One rule for every module's `threads` option.
#pragma once

#include <sched.h>

#include <thread>

namespace anomdiff::core {

[[nodiscard]] inline int resolve_thread_count(int requested) noexcept {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

// The CPUs this process may run on (its affinity mask: a container or `taskset` may allow fewer
// than the machine has), at least 1. More threads than these share CPUs, and dem's threads,
// whose waits spin before they block (core/thread_team.hpp), then run slower than one thread.
[[nodiscard]] inline int usable_cpus() noexcept {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return resolve_thread_count(0);
}

}  // namespace anomdiff::core
