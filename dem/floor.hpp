// The floor of the silo: a row of fixed wall grains of diameter d_w with centres at y = -d_w/2.
// The orifice of width D is the gap between the innermost floor grains left after opening, so
// the closed floor must hold an "edge grain" with its centre at |x| = D/2 + d_w/2 for the
// orifice to be exact. The preparation must not depend on the orifice wherever that can be had
// (one prepared pile per seed serves every orifice of the campaign), so:
//
//  - kRough (default): the edge grains of every shared orifice (kSharedOrifices) that fits are
//    laid first; the floor between consecutive edges (and from the axis to the first one) is
//    split into equal gaps of at most d_w, and from the outermost edge outwards grains follow
//    every d_w up to the side wall. For the paper's 3.8, 11 and 16 d this gives centres at
//    0, 0.8, 1.6, 2.4 | 3.3, 4.2, 5.1, 6.0 | 6.83, 7.67, 8.5 | 9.5, 10.5, ... (and mirrored):
//    spacings 0.8-1.0 d, pockets 0.08-0.13 d deep. An orifice that is not shared gets a floor
//    laid from its own edges (then the closed floor, and a pile prepared on it, belong to it).
//  - kUniform: grains every floor_spacing (0.1 d: a practically flat floor, bumps 0.0025 d).
//
// docs/interpretations.md "DEM: the floor".
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dem/params.hpp"

namespace anomdiff::dem {

// The orifices whose edges every rough floor holds [d]: the seed paper's three.
inline constexpr std::array<double, 3> kSharedOrifices = {3.8, 11.0, 16.0};

// True when the floor does not depend on silo.orifice (a shared orifice, or kUniform).
[[nodiscard]] bool floor_is_shared(const SiloParams& silo);

// x of the floor grains' centres, ascending, symmetric about 0.
[[nodiscard]] std::vector<double> floor_centres(const SiloParams& silo);

// What the closed floor depends on, for a prepared pile's settings: "shared" or the orifice.
[[nodiscard]] std::string floor_owner(const SiloParams& silo);

}  // namespace anomdiff::dem
