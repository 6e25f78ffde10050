// The heap `fit` fills is advised for transparent huge pages (cli/huge_page_heap.hpp): after
// the call, a block the size of a track's arrays lies in a mapping the kernel marks eligible.
#include "cli/huge_page_heap.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace anomdiff::cli {
namespace {

// The THPeligible field of the /proc/self/smaps mapping holding `address` (-1: none found).
// (Unused in the ASan build, where there is no advised heap to look at.)
[[maybe_unused]] int thp_eligible(const void* address) {
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    unsigned long begin = 0, end = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx ", &begin, &end) == 2 && line.find(' ') != 0 &&
        line.find(':') > line.find('-')) {
      inside = begin <= a && a < end;
    } else if (inside && line.rfind("THPeligible:", 0) == 0) {
      return std::atoi(line.c_str() + 12);
    }
  }
  return -1;
}

[[maybe_unused]] bool kernel_has_thp() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(f, modes);
  return !modes.empty() && modes.find("[never]") == std::string::npos;
}

TEST(HugePageHeap, AdvisesTheHeapThatLaterBlocksComeFrom) {
  prepare_huge_page_heap(std::size_t{64} << 20);
  void* block = std::malloc(std::size_t{8} << 20);  // a 10^6-frame track's x and y
  ASSERT_NE(block, nullptr);
#if defined(__SANITIZE_ADDRESS__)
  // ASan's allocator is not glibc's brk heap: the call must leave it alone (it did: the block
  // above was allocated), and there is nothing advised to look for.
  SUCCEED() << "ASan build: the heap is ASan's, prepare_huge_page_heap does nothing by design";
#else
  ASSERT_TRUE(kernel_has_thp()) << "this kernel has transparent huge pages off: nothing to test";
  EXPECT_EQ(thp_eligible(block), 1) << "the block's mapping is not advised for huge pages";
#endif
  std::free(block);
}

}  // namespace
}  // namespace anomdiff::cli
