// The pair pass of the force loop (dem/pair_loop.hpp): the mobile pairs of the half list,
// evaluated as many at a time as the CPU's widest vector unit holds (Google Highway's run-time
// dispatch: SSE4 two at a time, AVX2 four, AVX-512 eight, else one). The binary is built for
// the portable x86-64 baseline; the dispatch picks the target on the first call.
//
// Every target computes, in each lane, exactly the IEEE operations of the scalar kernel of
// dem/pair_kernel.hpp in the same order (no contraction into fused multiply-adds: the file is
// compiled with -ffp-contract=off; std::max/std::min and copysign as compare-and-select and
// sign-bit operations), so the forces are bit for bit the same on every CPU and equal to
// half_pair_force's (tests/dem/pair_kernel_test.cpp checks each target the CPU runs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/pair_kernel.hpp"
#include "dem/params.hpp"

namespace anomdiff::dem {

// out[k] = the force of pair {first[k], second[k]} from the first grain's side (as
// half_pair_force gives it) for k in [begin, end).
void evaluate_pairs(const ContactParams& c,
                    const PairInputs& g,
                    const int* first,
                    const int* second,
                    std::size_t begin,
                    std::size_t end,
                    PairForce* out);

// The wall grains' arrays the wall pass reads (a wall grain is at rest).
struct WallInputs {
  const double *x, *y, *radius;
};

// out[k] = the force of mobile grain grain[k] against wall grain wall[k], from the mobile
// grain's side (as pair_force with grain_at_rest gives it; torque_second is the wall's), for
// k in [begin, end).
void evaluate_wall_pairs(const ContactParams& c,
                         const PairInputs& g,
                         const WallInputs& w,
                         const int* grain,
                         const int* wall,
                         std::size_t begin,
                         std::size_t end,
                         PairForce* out);

// The name of the target evaluate_pairs runs on this CPU ("AVX3", "AVX2", "SSE4", ...).
[[nodiscard]] std::string pair_pass_target();

// The Highway targets compiled into this binary that this CPU can run (bit masks), best first.
[[nodiscard]] std::vector<std::int64_t> pair_pass_targets();
// Restricts the dispatch to `target` (one of pair_pass_targets()), 0 to undo: for the tests
// and the bench that compare the targets. (Highway's mock is global: it restricts the drift's
// dispatch, dem/drift_pass.hpp, too.)
void force_pair_pass_target(std::int64_t target);

}  // namespace anomdiff::dem
