// Backs the heap that `fit` is about to fill with transparent huge pages.
//
// Why: reading a trajectory puts every sample into fresh memory (16 bytes a sample, in each
// particle's own arrays), and on the virtual machines this project runs on a first touch of a
// 4 KiB page costs about 10 us: a 1000 x 500 CSV's 3458 page faults were a third of its 92 ms
// `fit`. The kernel serves a region advised with MADV_HUGEPAGE in 2 MiB pages instead (770
// faults, 64 ms, `perf stat -e page-faults`), but glibc advises its heap only when told by the
// environment (GLIBC_TUNABLES=glibc.malloc.hugetlb=1), which a program cannot set for itself.
// So the main heap is grown once by the expected size, advised, and left grown (its top is not
// trimmed), and the threads allocate from it (one arena). Untouched pages cost no memory; what
// is touched is rounded up to 2 MiB. Results do not change: only where the bytes live.
#pragma once

#include <cstddef>

namespace anomdiff::cli {

// Grows the main heap by about `bytes` (at most a quarter of the machine's memory) and advises
// it for huge pages. Does nothing where that cannot be done as intended (the kernel has no
// transparent huge pages, the allocator is not glibc's main arena, e.g. under ASan); a failure
// here only leaves the speed as it was.
void prepare_huge_page_heap(std::size_t bytes);

}  // namespace anomdiff::cli
