#include "dem/silo.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dem/floor.hpp"

namespace anomdiff::dem {

namespace {
constexpr double kRandomPackingFraction = 0.82;  // 2D random packing of frictional disks
constexpr double kHopperClearance = 3.0;         // hopper outlet above the estimated fill [d]
}  // namespace

SiloGeometry build_silo(const SiloParams& silo, const ProtocolParams& protocol) {
  SiloGeometry g;
  const double dw = silo.wall_grain_diameter, rw = 0.5 * dw;
  const double half_w = 0.5 * silo.width;
  const double max_r = 0.5 * (1.0 + silo.polydispersity);
  // Mean disk area with diameters uniform in [1-p, 1+p]: (pi/4) (1 + p^2/3).
  const double grain_area =
      0.25 * std::numbers::pi * (1.0 + silo.polydispersity * silo.polydispersity / 3.0);
  g.fill_height = silo.grains * grain_area / (kRandomPackingFraction * silo.width);

  // Floor (dem/floor.hpp): the same for every shared orifice, so that the preparation does not
  // depend on it; the orifice is cut out at opening (SiloSimulation::open_outlet).
  for (double x : floor_centres(silo)) g.walls.add(x, -rw, rw, WallGroup::kBottom);

  // Hopper: 45-degree walls from the outlet half-width a up to the side walls.
  const double a = protocol.hopper_outlet_fraction * half_w;
  g.hopper_y = g.fill_height + kHopperClearance;
  const double rise = half_w - a;
  const int n_hopper = static_cast<int>(std::ceil(rise * std::numbers::sqrt2 / dw));
  for (int k = 0; k <= n_hopper && rise > 0; ++k) {
    const double u = static_cast<double>(k) / n_hopper;
    const double x = a + rw + u * rise, y = g.hopper_y - rw + u * rise;
    g.walls.add(-x, y, rw, WallGroup::kHopper);
    g.walls.add(x, y, rw, WallGroup::kHopper);
  }

  // Lattice above the hopper, pitch s, kept one radius off the side walls.
  const double s = protocol.lattice_spacing * 2.0 * max_r;
  const int per_row = static_cast<int>(std::floor((silo.width - 2.0 * max_r) / s)) + 1;
  if (per_row < 1) {
    throw std::invalid_argument("SiloParams.width = " + std::to_string(silo.width) +
                                ": too narrow for one lattice row");
  }
  const int rows = (silo.grains + per_row - 1) / per_row;
  g.lattice_y = g.hopper_y + rise + s;
  const double x0 = -0.5 * (per_row - 1) * s;
  for (int k = 0; k < silo.grains; ++k) {
    g.lattice_x.push_back(x0 + (k % per_row) * s);
    g.lattice_y_sites.push_back(g.lattice_y + (k / per_row) * s);
  }
  g.top_y = g.lattice_y + rows * s + 2.0;

  // Side walls from the bottom row up to the lid, and the lid.
  for (double y = -rw; y <= g.top_y + 1e-9; y += dw) {
    g.walls.add(-(half_w + rw), y, rw, WallGroup::kSide);
    g.walls.add(half_w + rw, y, rw, WallGroup::kSide);
  }
  for (double x = -half_w + rw; x <= half_w - rw + 1e-9; x += dw) {
    g.walls.add(x, g.top_y + rw, rw, WallGroup::kHopper);
  }
  return g;
}

}  // namespace anomdiff::dem
