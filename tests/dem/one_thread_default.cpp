// The dem test binary runs one OpenMP thread unless a test asks for more (Determinism sets 2):
// tiny systems gain nothing from threads, and spinning threads on a loaded machine make the
// suite many times slower.
#include <omp.h>

namespace {
const bool kOneThread = [] {
  omp_set_num_threads(1);
  return true;
}();
}  // namespace
