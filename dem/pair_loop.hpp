// The one pair loop (HOOMD's PotentialPair<evaluator> shape): the pair kernel of
// dem/pair_kernel.hpp evaluated over the Verlet list (dem/neighbor_list.hpp), then a
// `finish(begin, end, thread)` action called as soon as the forces and torques of a block of
// grains [begin, end) are stored, on the thread (0, 1, ... of the core/thread_team.hpp team that
// runs the loop) that owns them. compute_forces
// passes no action; System::kick passes the integrator's HalfKick (dem/integrator.hpp), so the
// second half kick runs in the same parallel region as the forces it needs, one pass per step.
//
// Two passes, each thread doing both for a range of grains of its own (thread_grains), with one
// barrier between them:
//   1. every mobile pair i < j of the half list is evaluated once, from i's side; the result is
//      stored per pair;
//   2. every mobile grain i sums its pairs in the order of its full, sorted list (neighbours
//      j ascending: -F for j < i, +F for j > i), then its wall pairs (evaluated like the
//      mobile ones in pass 1) in ascending wall index.
// Evaluating pair {i, j} from j's side would give exactly -F (r_ij, v_ij, n and s flip sign
// exactly, a_i w_i + a_j w_j is commutative), so the sums are bit for bit those of a gather
// that evaluates each pair from both sides and of the O(N^2) sweep of dem/forces.cpp: Newton's
// third law holds bit for bit, and the result depends neither on the number of threads nor on
// when the list was built (a pair out of contact adds exactly +0 or -0, which leaves a sum
// unchanged).
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "dem/loop_team.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/pair_pass.hpp"
#include "dem/params.hpp"
#include "dem/particles.hpp"

namespace anomdiff::dem {

// Scratch space of the pair pass, kept between steps so that it is not reallocated.
using PairForces = std::vector<PairForce>;

// The finish action of a loop that only computes forces.
struct NoFinish {
  void operator()(std::size_t, std::size_t, std::size_t) const noexcept {}
};
// Grains per call of the finish action: a multiple of every target's lane count (the kick's
// vector pass, dem/drift_pass.hpp), its forces still in L1 when it runs.
inline constexpr std::size_t kGrainBlock = 64;

// The grains [begin, end) of thread t of `threads`: whole blocks of kGrainBlock grains (the
// last may be shorter), as many blocks for each thread as an even split gives. (Splitting by
// the work of the blocks' pairs instead, 2 a pair and 1 a grain, moves the boundary between
// grains that the silo's order mixes in height and was slower: docs/dem.md.)
[[nodiscard]] inline std::pair<std::size_t, std::size_t> thread_grains(std::size_t n,
                                                                       std::size_t t,
                                                                       std::size_t threads) {
  const std::size_t blocks = (n + kGrainBlock - 1) / kGrainBlock;
  return {std::min(n, blocks * t / threads * kGrainBlock),
          std::min(n, blocks * (t + 1) / threads * kGrainBlock)};
}

// Overwrites p.fx, p.fy, p.torque with the contact forces (gravity is the integrator's), then
// calls finish(begin, end, thread) for each block of kGrainBlock grains, in the same parallel
// loop, on as many threads as omp_get_max_threads() says (the thread count of every parallel
// loop of dem).
template <class Finish>
void for_each_contact_force(const ContactParams& c,
                            Particles& p,
                            const WallGrains& w,
                            const NeighborList& list,
                            PairForces& scratch,
                            const Finish& finish) {
  const std::size_t n = p.size();
  const std::size_t pairs = list.pair_count();
  const std::size_t wall_pairs = list.wall_pair_count();
  scratch.resize(pairs + wall_pairs);  // the mobile pairs' results, then the wall pairs'
  PairForce* pf = scratch.data();
  PairForce* wf = pf + pairs;
  const int* first = list.pair_first().data();
  const int* second = list.pair_second().data();
  const int* wall_grain = list.wall_pair_grain().data();
  const int* wall = list.wall_pair_wall().data();
  const WallInputs win{w.x.data(), w.y.data(), w.radius.data()};
  double* fx = p.fx.data();
  double* fy = p.fy.data();
  double* tq = p.torque.data();
  const ContactParams cp = c;  // a local copy: the stores to pf cannot alias it
  const PairInputs in{p.x.data(),     p.y.data(),      p.vx.data(),          p.vy.data(),
                      p.omega.data(), p.radius.data(), list.common_radius(), n};
  core::ThreadTeam& team = loop_team();
  team.run([&](std::size_t t) {
    // Each thread's own copy of the action: its pointers stay in registers instead of being
    // loaded again through the shared object after every store of the loop.
    const Finish finish_here = finish;
    // Thread t owns a range of whole grain blocks and everything of its grains: the mobile pairs
    // whose first grain it owns (a range of the half list, which is sorted by first grain), their
    // wall pairs, their sums and their finish action, so that only pairs that join grains of two
    // threads move cache lines between cores. Each range is evaluated by dem/pair_pass.hpp with
    // the CPU's widest vector unit.
    const auto [grain_begin, grain_end] = thread_grains(n, t, team.threads());
    evaluate_pairs(cp, in, first, second, list.pairs_below(grain_begin),
                   list.pairs_below(grain_end), pf);
    evaluate_wall_pairs(cp, in, win, wall_grain, wall, list.wall_pairs_below(grain_begin),
                        list.wall_pairs_below(grain_end), wf);
    team.barrier();  // every pair is evaluated before any grain sums
    for (std::size_t block_begin = grain_begin; block_begin < grain_end;
         block_begin += kGrainBlock) {
      const std::size_t block_end = std::min(grain_end, block_begin + kGrainBlock);
      for (std::size_t i = block_begin; i < block_end; ++i) {
        double sfx = 0.0, sfy = 0.0, stq = 0.0;
        // For j < i, i is the pair's second grain: -F and torque_second, the pairs found through
        // the pair index; for j > i, +F and torque_first, i's own pairs, which follow one another
        // in the half list (no index to read). sfx + (-f.fx) is IEEE's definition of
        // sfx - f.fx.
        for (const int k : list.lower_pairs_of(i)) {
          const PairForce& f = pf[k];
          sfx += -f.fx;
          sfy += -f.fy;
          stq += f.torque_second;
        }
        const auto [own_begin, own_end] = list.pairs_of(i);
        for (std::size_t k = own_begin; k < own_end; ++k) {
          sfx += pf[k].fx;
          sfy += pf[k].fy;
          stq += pf[k].torque_first;
        }
        // Then the walls, ascending. A wall pair out of contact adds +0 or -0, which leaves a
        // sum unchanged (it is never -0: it starts at +0, and x + -x is +0), so adding every
        // pair equals adding only those in contact.
        const auto [walls_begin, walls_end] = list.wall_pairs_of(i);
        for (std::size_t k = walls_begin; k < walls_end; ++k) {
          sfx += wf[k].fx;
          sfy += wf[k].fy;
          stq += wf[k].torque_first;
        }
        fx[i] = sfx;
        fy[i] = sfy;
        tq[i] = stq;
      }
      finish_here(block_begin, block_end, t);
    }
  });
}

}  // namespace anomdiff::dem
