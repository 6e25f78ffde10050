// Geometry of the seed paper's container, built of fixed grains (rough, dissipative walls):
//
//        lid (removed at opening)                         y = top
//   |  o o o o o o   lattice of mobile grains  o o o   |
//   |\                                                /|  hopper: 45-degree walls from the
//   |  \______ outlet (hopper_outlet_fraction W) ___/   |  side walls down to the outlet
//   |                                                  |  (removed at opening)
//   |           flat-bottomed silo, width W            |
//   |_________ floor (orifice of width D cut at opening) ______|  y = 0: bottom surface
//
// The floor (dem/floor.hpp) is a row of wall grains with centres at y = -r_w, the side walls
// at x = +-(W/2 + r_w). At opening the floor grains reaching into |x| < D/2 are removed; the
// orifice of width D is the gap between the innermost remaining floor grains.
// docs/interpretations.md "DEM: the floor".
#pragma once

#include <vector>

#include "dem/params.hpp"
#include "dem/particles.hpp"

namespace anomdiff::dem {

struct SiloGeometry {
  WallGrains walls;
  double fill_height = 0.0;  // estimated settled height at packing fraction 0.82 [d]
  double hopper_y = 0.0;     // height of the hopper outlet [d]
  double lattice_y = 0.0;    // lowest lattice row [d]
  double top_y = 0.0;        // the lid [d]
  std::vector<double> lattice_x, lattice_y_sites;  // initial grain centres
};

// Throws std::invalid_argument if the lattice does not fit a row (width too small).
[[nodiscard]] SiloGeometry build_silo(const SiloParams& silo, const ProtocolParams& protocol);

}  // namespace anomdiff::dem
