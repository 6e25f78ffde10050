// The first half kick and the drift of dem/integrator.hpp over a range of grains, as many grains
// at a time as the CPU's widest vector unit holds (Google Highway's run-time dispatch, as the
// pair pass, dem/pair_pass.hpp). Each lane does the scalar IEEE operations of HalfKick and the
// drift in their order (no fused multiply-adds: -ffp-contract=off), so the state is bit for bit
// the scalar loop's on every target (tests/dem/drift_pass_test.cpp checks each target;
// force_pair_pass_target of dem/pair_pass.hpp restricts this dispatch too).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace anomdiff::dem {

struct DriftArrays {
  double *x, *y, *vx, *vy, *omega;
  const double *fx, *fy, *torque, *inv_mass, *inv_inertia;
  // The neighbour list's positions at its build, or null: then no displacement is measured.
  const double *x0, *y0;
};

// v += h (F/m - g e_y), omega += h T/I for grains [begin, end): HalfKick's operations, as
// many grains at a time as the vector unit holds (x, y, x0, y0 are not used).
void half_kick_grains(
    const DriftArrays& a, std::size_t begin, std::size_t end, double h, double gravity);

// What a drift measures on its way: the largest squared displacement from (x0, y0) (0 without
// x0, or for no grains) and the lowest height after the drift (+inf for no grains, NaN when a
// height is NaN: a caller that skips work when lowest_y >= y then does it).
struct DriftExtent {
  double max_displacement2 = 0.0;
  double lowest_y = std::numeric_limits<double>::infinity();
};
// Both of two extents (max, and a min that keeps a NaN): exact in any order.
[[nodiscard]] inline DriftExtent both(const DriftExtent& a, const DriftExtent& b) noexcept {
  const bool b_lower =
      std::isnan(b.lowest_y) || (!std::isnan(a.lowest_y) && b.lowest_y < a.lowest_y);
  return {std::max(a.max_displacement2, b.max_displacement2), b_lower ? b.lowest_y : a.lowest_y};
}

// v += h (F/m - g e_y), omega += h T/I, then x += dt v, for grains [begin, end).
DriftExtent drift_grains(
    const DriftArrays& a, std::size_t begin, std::size_t end, double dt, double h, double gravity);

}  // namespace anomdiff::dem
