#include "dem/memory_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace anomdiff::dem {

namespace {

// Per grain: 12 particle arrays (96 B), the lattice site (16), neighbour lists with their
// capacities (16 mobile + 8 wall ints, the pair index, half list, counts: ~300), output
// state (40) and the checkpoint's copy and serialised form (~300): ~750 B, rounded up.
constexpr double kBytesPerGrain = 1024.0;
// Per wall grain: x, y, radius, group (28 B) and the same three copies.
constexpr double kBytesPerWallGrain = 128.0;
// Per cell of the velocity field: sum and count (16 B), kept in the state and its copies.
constexpr double kBytesPerFieldCell = 64.0;
// The two cell lists are clamped to 4096 x 4096 cells of 4 B (dem/neighbor_list.cpp).
constexpr double kCellListCap = 2.0 * 4096.0 * 4096.0 * 4.0;
constexpr double kPackingFraction = 0.82;  // as dem/silo.cpp's estimate of the fill height
constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

}  // namespace

MemoryEstimate estimate_memory(const SiloConfig& c) noexcept {
  const SiloParams& s = c.silo;
  const double n = std::max(0.0, static_cast<double>(s.grains));
  const double w = std::max(0.0, s.width);
  const double dw = s.wall_grain_diameter > 0 ? s.wall_grain_diameter : 1.0;
  const double max_d = 1.0 + s.polydispersity;
  const double pitch = std::max(1.0, c.protocol.lattice_spacing) * max_d;
  const double fill = w > 0 ? n * 0.785 / (kPackingFraction * w) : 0.0;
  // Height of the silo: fill, hopper rise (w/2), the lattice rows above it.
  const double per_row = std::max(1.0, std::floor(w / pitch));
  const double height = fill + 0.5 * w + std::ceil(n / per_row) * pitch + 10.0;
  const double floor_spacing =
      s.floor == FloorLayout::kUniform && s.floor_spacing > 0 ? s.floor_spacing : 0.8;
  const double wall_grains = w / floor_spacing + 2.0 * height / dw + w / dw + 1.5 * w / dw;
  const double cell = c.output.field_cell > 0 ? c.output.field_cell : 1.0;
  const double field_cells = std::ceil(w / cell + 1.0) * std::ceil((1.2 * fill + 2.0) / cell + 1.0);
  MemoryEstimate e;
  e.grains = kBytesPerGrain * n;
  e.walls = kBytesPerWallGrain * wall_grains;
  e.grids = kBytesPerFieldCell * field_cells + kCellListCap;
  return e;
}

double available_memory() noexcept {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  double bytes =
      pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 1e300;
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  double limit = 0;
  if (cgroup >> limit && limit > 0) bytes = std::min(bytes, limit);  // "max": no limit
  return bytes;
}

void check_memory(const SiloConfig& c, double available) {
  if (available < 0) available = available_memory();
  const MemoryEstimate e = estimate_memory(c);
  if (!(e.total() <= available)) {
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "SiloParams.grains = %d, width = %.6g: the run needs about %.3g GiB of memory "
                  "(grains %.3g, walls %.3g, grids %.3g GiB), more than the %.3g GiB available",
                  c.silo.grains, c.silo.width, e.total() / kGiB, e.grains / kGiB, e.walls / kGiB,
                  e.grids / kGiB, available / kGiB);
    throw std::invalid_argument(msg);
  }
}

}  // namespace anomdiff::dem
