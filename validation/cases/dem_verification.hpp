// Verification of the DEM for the report: the two-disk collision against an independent GSL
// integration of the contact ODE (restitution, contact time, their order in dt), energy
// conservation without damping (order 2 of velocity Verlet), and the neighbour list against
// brute force (pairs and forces) on random packings. The computations are those of
// tests/dem (validation/reference/two_disk_collision.hpp, random_packing.hpp).
#pragma once

#include <vector>

#include "validation/check.hpp"

namespace anomdiff::validation {

[[nodiscard]] std::vector<Check> dem_verification();

}  // namespace anomdiff::validation
