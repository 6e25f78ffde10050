// An estimate of a silo run's memory before anything is allocated, so that a size beyond the
// machine (SiloParams.grains = 2e9, width = 1e12) is refused at once instead of growing until
// the kernel kills the process (issue 14, item 7). The estimate is deliberately generous (an
// upper bound within a factor of about 2 for the default settings): what it refuses could not
// run; what it accepts may still be slow.
#pragma once

#include "dem/params.hpp"

namespace anomdiff::dem {

struct MemoryEstimate {
  double grains = 0;  // [bytes] per-grain state, neighbour lists, outputs, checkpoint copies
  double walls = 0;   // [bytes] wall grains (floor, hopper, sides, lid)
  double grids = 0;   // [bytes] cell lists and the velocity-field grid
  [[nodiscard]] double total() const noexcept { return grains + walls + grids; }
};

// Pure: from the configuration only (no allocation; any finite size).
[[nodiscard]] MemoryEstimate estimate_memory(const SiloConfig& c) noexcept;

// The memory this process may use [bytes]: the physical memory, or the cgroup's limit
// (/sys/fs/cgroup/memory.max) when that is lower.
[[nodiscard]] double available_memory() noexcept;

// Throws std::invalid_argument naming the sizes and both figures when the estimate exceeds
// `available` (default: available_memory()).
void check_memory(const SiloConfig& c, double available = -1.0);

}  // namespace anomdiff::dem
