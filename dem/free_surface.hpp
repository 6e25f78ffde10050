// The pile's free surface, from the grains that touch the pile: a grain in flight (reinserted
// and not yet landed, or thrown up) is never part of it. Used by the reinsertion rule
// (dem/reinsertion.hpp) and by the whole-run checks of summary.json (fill height, airborne
// grains): docs/interpretations.md "DEM: reinsertion".
//
// "Touching" allows a gap of kTouchGap: the top of a flowing pile is under almost no pressure,
// its grains overlap by (m g / k_n)^{2/3} ~ 5e-4 d when at rest and part under any velocity
// fluctuation, so at any instant ~4 % of the grains of a 5000-grain discharge (nearly all of
// them in the top layer) have no overlap at all. A gap of 0.1 d takes a grain separating at a
// typical 0.3 d/tau a third of a tau to open; a grain that close to a neighbour is part of the
// pile, one further away is in the air.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"

namespace anomdiff::dem {

inline constexpr double kTouchGap = 0.1;       // [d]
inline constexpr double kSurfaceColumn = 2.0;  // [d] columns of the free surface: two grains

// The pile: the grains connected to the floor through a chain of touching grains (closer than
// R_i + R_j + gap), none of them in `excluded` (reinserted grains in flight). A cluster of
// grains falling together touches itself but not the pile, so it is not part of it. Returns
// 1 for a grain of the pile, 0 otherwise (the `contacts` of free_surface and reinsertion). A
// pair that approached within the gap since the list's last build may be missed, which only
// delays its count by the few steps until the next build.
[[nodiscard]] std::vector<int> pile_grains(const Particles& p,
                                           const WallGrains& w,
                                           const NeighborList& list,
                                           const std::vector<std::int32_t>& excluded,
                                           double gap = kTouchGap);

// The silo's width in columns of `column` d: in each, the highest top (y + R) of a grain with
// contacts > 0 (of the pile, with pile_grains) whose centre lies in it; 0 where there is none.
struct FreeSurface {
  double x0 = 0.0, column = 1.0;
  std::vector<double> top;
  double fill_height = 0.0;  // the mean of top [d]
  long airborne = 0;         // grains with contacts = 0 above their column's top (y > top)
};

[[nodiscard]] FreeSurface free_surface(const Particles& p,
                                       const std::vector<int>& contacts,
                                       double width,
                                       double column);

// Packing fraction of the bulk: the area of the grains whose centres lie in the rectangle
// |x| < W/2 - margin, margin < y < height - margin, over its area (0 if it is empty).
[[nodiscard]] double bulk_packing_fraction(const Particles& p,
                                           double width,
                                           double height,
                                           double margin);

}  // namespace anomdiff::dem
