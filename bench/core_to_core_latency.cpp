// The round trip of one cache line between two CPUs (bench/cache_line_round_trip.hpp).
//   core_to_core_latency [CPU_A CPU_B [ROUNDS]]      (default 0 1 200000)
#include <cstdio>
#include <cstdlib>

#include "bench/cache_line_round_trip.hpp"

int main(int argc, char** argv) {
  const int a = argc > 1 ? std::atoi(argv[1]) : 0;
  const int b = argc > 2 ? std::atoi(argv[2]) : 1;
  const long rounds = argc > 3 ? std::atol(argv[3]) : 200000;
  if (a == b || rounds < 1) {
    // On one CPU each wait would last a scheduler time slice.
    std::fprintf(stderr, "usage: %s [CPU_A CPU_B [ROUNDS]]: two different CPUs, ROUNDS >= 1\n",
                 argv[0]);
    return 2;
  }
  const auto ns = anomdiff::bench::cache_line_round_trip_ns(a, b, rounds);
  if (!ns) {
    std::fprintf(stderr, "core_to_core_latency: cannot pin to CPUs %d and %d\n", a, b);
    return 2;
  }
  std::printf("CPUs %d <-> %d: cache-line round trip %.1f ns (%ld rounds)\n", a, b, *ns, rounds);
  return 0;
}
