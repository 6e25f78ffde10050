// The pair loop, in two passes over the Verlet list (dem/neighbor_list.hpp):
//   1. every mobile pair i < j of the half list is evaluated once through the kernel of
//      dem/contact.hpp, from i's side; the result is stored per pair;
//   2. every mobile grain i sums its pairs in the order of its full, sorted list (neighbours
//      j ascending: -F for j < i, +F for j > i), then its wall contacts in ascending index.
// Evaluating pair {i, j} from j's side would give exactly -F (r_ij, v_ij, n and s flip sign
// exactly, a_i w_i + a_j w_j is commutative), so the sums are bit for bit those of a gather
// that evaluates each pair from both sides and of the O(N^2) sweep below: Newton's third law
// holds bit for bit, and the result depends neither on the number of threads nor on when the
// list was built (a pair out of contact adds exactly +0 or -0, which leaves a sum unchanged).
#pragma once

#include <array>
#include <vector>

#include "dem/neighbor_list.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/params.hpp"
#include "dem/particles.hpp"

namespace anomdiff::dem {

// Scratch space of the pair pass, kept between steps so that it is not reallocated.
using PairForces = std::vector<PairForce>;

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
// compute_forces, then half_kick (dem/integrator.hpp) of each grain in the same pass: the same
// floating-point operations as the two calls, in one parallel region per step.
void compute_forces_and_half_kick(const ContactParams& c,
                                  Particles& p,
                                  const WallGrains& w,
                                  const NeighborList& list,
                                  PairForces& scratch,
                                  double dt,
                                  double gravity);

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
