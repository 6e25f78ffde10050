// The cost of a first touch of fresh memory: maps MIB MiB (aligned to 2 MiB), optionally
// advised for transparent huge pages, writes one byte a 4 KiB page, and prints the time per
// MiB; then writes it all again (memory already there) for comparison. On a virtual machine
// whose host backs the guest's free pages lazily the first figure moves by ten times from one
// minute to the next (docs/stats.md "Time": why a fit's time moves with the machine's state).
//   first_touch [MIB [huge|small]]      (default 64 huge)
#include <sys/mman.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  const long mib = argc > 1 ? std::atol(argv[1]) : 64;
  const std::string kind = argc > 2 ? argv[2] : "huge";
  if (mib < 1 || (kind != "huge" && kind != "small")) {
    std::fprintf(stderr, "usage: %s [MIB [huge|small]]: MIB >= 1\n", argv[0]);
    return 2;
  }
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  const std::size_t bytes = static_cast<std::size_t>(mib) << 20;
  void* mapped =
      mmap(nullptr, bytes + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) {
    std::perror("first_touch: mmap");
    return 1;
  }
  const auto address = (reinterpret_cast<std::uintptr_t>(mapped) + kHuge - 1) & ~(kHuge - 1);
  auto* p = reinterpret_cast<char*>(address);
  if (kind == "huge") madvise(p, bytes, MADV_HUGEPAGE);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < bytes; i += 4096) p[i] = 1;
  const auto t1 = Clock::now();
  std::memset(p, 2, bytes);
  const auto t2 = Clock::now();
  const double first = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double again = std::chrono::duration<double, std::milli>(t2 - t1).count();
  std::printf("%ld MiB in %s pages: first touch %.2f ms (%.3f ms/MiB), all written again %.2f ms\n",
              mib, kind == "huge" ? "huge" : "4 KiB", first, first / static_cast<double>(mib),
              again);
  munmap(mapped, bytes + kHuge);
  return 0;
}
