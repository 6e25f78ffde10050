// The contact forces of all grains: the pair loop of dem/pair_loop.hpp over the Verlet list,
// and, for tests and output, the same kernel (dem/pair_kernel.hpp) by an O(N^2) sweep and on
// the walls alone.
#pragma once

#include <array>

#include "dem/neighbor_list.hpp"
#include "dem/pair_loop.hpp"
#include "dem/params.hpp"
#include "dem/particles.hpp"

namespace anomdiff::dem {

// Overwrites p.fx, p.fy, p.torque (contact forces only; gravity is the integrator's).
void compute_forces(const ContactParams& c,
                    Particles& p,
                    const WallGrains& w,
                    const NeighborList& list);
void compute_forces(const ContactParams& c,
                    Particles& p,
                    const WallGrains& w,
                    const NeighborList& list,
                    PairForces& scratch);

// The same forces by an O(N^2) sweep over all pairs; the reference for tests.
void compute_forces_brute_force(const ContactParams& c, Particles& p, const WallGrains& w);

// Total force exerted by the mobile grains on the wall grains of each WallGroup (index =
// group value), e.g. the load on the bottom. Serial and only for output.
struct WallLoad {
  std::array<double, 4> fx{}, fy{};
};
[[nodiscard]] WallLoad wall_load(const ContactParams& c,
                                 const Particles& p,
                                 const WallGrains& w,
                                 const NeighborList& list);

// Elastic energy of all contacts, sum of (2/5) k_n xi^{5/2} (tests of energy conservation).
[[nodiscard]] double elastic_energy(const ContactParams& c,
                                    const Particles& p,
                                    const WallGrains& w);

}  // namespace anomdiff::dem
