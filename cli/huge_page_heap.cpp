#include "cli/huge_page_heap.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

namespace anomdiff::cli {

void prepare_huge_page_heap(std::size_t bytes) {
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  constexpr std::size_t kPiece = std::size_t{16} << 20;
  // glibc's largest mmap threshold (half its 64 MiB heap size) and its initial one.
  constexpr int kMaxMmapThreshold = 32 << 20, kDefaultMmapThreshold = 128 * 1024;
  // The grown top must stay below M_TRIM_THRESHOLD, an int.
  constexpr std::size_t kMaxBytes = std::size_t{7} << 28;  // 1.75 GiB
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return;
  const std::size_t quarter = static_cast<std::size_t>(pages) / 4 * static_cast<std::size_t>(page);
  const std::size_t pieces = std::min({bytes, quarter, kMaxBytes}) / kPiece;
  if (pieces == 0) return;  // too small to gain
  // One arena, the main (brk) one, so that the worker threads' blocks come from the advised
  // heap too; its top kept instead of trimmed, so that the grown heap stays.
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  // Pieces below the threshold come from the heap, not from mappings of their own; freed, they
  // merge into its top.
  mallopt(M_MMAP_THRESHOLD, kMaxMmapThreshold);
  std::vector<void*> grown;
  for (std::size_t i = 0; i < pieces; ++i) {
    void* piece = std::malloc(kPiece);
    if (piece == nullptr) break;
    grown.push_back(piece);
  }
  mallopt(M_MMAP_THRESHOLD, kDefaultMmapThreshold);
  if (grown.empty()) return;
  const auto first = reinterpret_cast<std::uintptr_t>(grown.front());
  const auto last = reinterpret_cast<std::uintptr_t>(grown.back());
  for (void* piece : grown) std::free(piece);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Only when the pieces lay in order in glibc's brk heap, up to its end: else the range would
  // span mappings that are not ours to advise (another allocator, a heap that is not contiguous).
  const std::size_t span = grown.size() * kPiece;
  if (!(first < last && last < end && end - first >= span && end - first <= span + 2 * kHugePage)) {
    return;
  }
  const std::uintptr_t begin = (first + kHugePage - 1) & ~(kHugePage - 1);
  if (begin < end) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace anomdiff::cli
