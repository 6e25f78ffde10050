// The pair loop: for every mobile grain, gather the contact forces and torques of its Verlet
// neighbours (mobile, then walls, each in ascending index) through the kernel of
// dem/contact.hpp. Each pair is evaluated from both sides; the two evaluations are exact
// negatives of each other in floating point (r_ij, v_ij, n and s flip sign exactly and
// a_i w_i + a_j w_j is commutative), so Newton's third law holds bit for bit, and the result
// does not depend on the number of threads.
#pragma once

#include <array>

#include "dem/neighbor_list.hpp"
#include "dem/params.hpp"
#include "dem/particles.hpp"

namespace anomdiff::dem {

// Overwrites p.fx, p.fy, p.torque (contact forces only; gravity is the integrator's).
void compute_forces(const ContactParams& c,
                    Particles& p,
                    const WallGrains& w,
                    const NeighborList& list);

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
