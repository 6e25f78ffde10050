// A diagnostic, not a comparison: how the force loop splits a silo between threads
// (dem/pair_loop.hpp thread_grains: thread t owns a contiguous range of grain indices, their
// pairs of the half list and their wall pairs). On this VM a cache line that one thread writes and
// the other reads costs a ~180 ns move between the vCPUs (bench/core_to_core_latency), so what
// matters is how many listed pairs join grains of different threads, and how far each thread's
// grains spread in height (docs/dem.md "Performance").
//   dem_thread_split FILE [THREADS]   FILE: a pile (anomdiff silo --prepare-pile) or a run's
//                                     checkpoint.bin; THREADS default 2
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "dem/checkpoint.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/pair_loop.hpp"

int main(int argc, char** argv) {
  using namespace anomdiff::dem;
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: dem_thread_split FILE [THREADS]\n");
    return 2;
  }
  const int threads = argc == 3 ? std::atoi(argv[2]) : 2;
  const std::optional<Checkpoint> c = read_checkpoint_file(argv[1]);
  if (!c || threads < 1) {
    std::fprintf(stderr, "dem_thread_split: %s: %s\n", argv[1],
                 c ? "THREADS must be >= 1" : "not a valid pile or checkpoint");
    return 2;
  }
  const Particles& p = c->simulation.particles;
  NeighborList list(0.25);  // the default skin
  list.build(p, c->simulation.walls);
  const std::size_t n = p.size();
  std::vector<std::size_t> begin(static_cast<std::size_t>(threads) + 1, n);
  for (int t = 0; t < threads; ++t) {
    begin[t] =
        thread_grains(n, static_cast<std::size_t>(t), static_cast<std::size_t>(threads)).first;
  }
  auto owner = [&](std::size_t i) {
    return std::upper_bound(begin.begin(), begin.end(), i) - begin.begin() - 1;
  };
  long crossing = 0;
  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    crossing += owner(static_cast<std::size_t>(list.pair_first()[k])) !=
                owner(static_cast<std::size_t>(list.pair_second()[k]));
  }
  std::printf("%zu grains, %zu listed pairs, %ld (%.1f %%) join grains of different threads\n", n,
              list.pair_count(), crossing,
              list.pair_count() ? 100.0 * crossing / list.pair_count() : 0.0);
  for (int t = 0; t < threads; ++t) {
    std::vector<double> y(p.y.begin() + begin[t], p.y.begin() + begin[t + 1]);
    if (y.empty()) continue;
    std::sort(y.begin(), y.end());
    auto at = [&](double f) { return y[static_cast<std::size_t>(f * (y.size() - 1))]; };
    std::printf("thread %d: grains %zu-%zu, height 10/50/90 %%: %.1f %.1f %.1f d\n", t, begin[t],
                begin[t + 1] - 1, at(0.1), at(0.5), at(0.9));
  }
  return 0;
}
