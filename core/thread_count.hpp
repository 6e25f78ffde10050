// How many threads a computation that was asked for `requested` uses: the request when it is
// positive, else (0, "as many as the machine has") std::thread::hardware_concurrency(), and 1
// when that is unknown (it may return 0). One rule for every module's `threads` option.
#pragma once

#include <thread>

namespace anomdiff::core {

[[nodiscard]] inline int resolve_thread_count(int requested) noexcept {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

}  // namespace anomdiff::core
