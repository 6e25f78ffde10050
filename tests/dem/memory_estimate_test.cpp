// The memory estimate of a silo run (dem/memory_estimate.hpp, issue 14 item 7): the paper's
// run fits in well under a GiB; sizes that grew memory until the process was killed
// (grains = 2e9, width = 1e12) are refused before anything is allocated.
#include <gtest/gtest.h>

#include <stdexcept>

#include "dem/memory_estimate.hpp"

namespace anomdiff::dem {
namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

TEST(MemoryEstimate, PaperRunIsSmall) {
  SiloConfig c;  // 5000 grains, width 50 d
  const MemoryEstimate e = estimate_memory(c);
  EXPECT_GT(e.total(), 5000 * 96.0);  // at least the particle arrays
  EXPECT_LT(e.total(), 1.0 * kGiB);
  EXPECT_NO_THROW(check_memory(c, 8.0 * kGiB));
}

TEST(MemoryEstimate, HugeSizesAreRefused) {
  SiloConfig grains;
  grains.silo.grains = 2'000'000'000;
  EXPECT_GT(estimate_memory(grains).grains, 1000.0 * kGiB);
  EXPECT_THROW(check_memory(grains, 128.0 * kGiB), std::invalid_argument);
  SiloConfig width;
  width.silo.width = 1e12;
  EXPECT_GT(estimate_memory(width).walls, 1000.0 * kGiB);
  EXPECT_THROW(check_memory(width, 128.0 * kGiB), std::invalid_argument);
}

TEST(MemoryEstimate, AvailableMemoryIsPositive) { EXPECT_GT(available_memory(), 0.0); }

}  // namespace
}  // namespace anomdiff::dem
