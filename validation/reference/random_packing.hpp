// Random disk packings and the O(N^2) pair sweep: the references of the neighbour-list tests
// (tests/dem/neighbor_list_test.cpp) and of the report's DEM verification.
#pragma once

#include <utility>
#include <vector>

#include "dem/particles.hpp"

namespace anomdiff::validation {

// n disks uniformly in [0, box)^2, radii 0.5 (1 +- polydispersity), unit mass, velocity
// components uniform in [-speed/2, speed/2) and spins in [-spin/2, spin/2): overlaps and near
// misses of every size.
[[nodiscard]] dem::Particles random_packing(
    int n, double box, double polydispersity, unsigned seed, double speed = 1.0, double spin = 1.0);

// Every pair i < j with centre distance < R_i + R_j + extra, in lexicographic order.
[[nodiscard]] std::vector<std::pair<int, int>> brute_force_pairs(const dem::Particles& p,
                                                                 double extra);

}  // namespace anomdiff::validation
