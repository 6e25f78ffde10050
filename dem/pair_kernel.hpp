// The pair kernel of the force loop (dem/pair_loop.hpp): the geometry of one contact (n, s,
// the overlap, v_n, v_s, the lever arms) and the contact law of dem/contact.hpp, written once
// as a template over the lane type (dem/lanes.hpp) and used everywhere a contact force is
// needed: the half list's mobile pairs (as many at a time as the CPU's vector unit holds,
// dem/pair_pass.hpp), the walls, the O(N^2) reference and the wall load.
//
// No branch: a quarter of the pairs of a dense pile are out of contact, in no pattern a branch
// predictor could learn. A pair out of contact is evaluated at xi = -0 (finite: its distance
// r >= R_i + R_j > 0) and its result multiplied by 0; in contact the factor is 1, which leaves
// every value unchanged. Callers that test the contact first (walls, brute force) skip the pair
// when the factor is 0, so a sum over contacts never sees a pair out of contact.
#pragma once

#include <cstddef>
#include <limits>

#include "dem/contact.hpp"
#include "dem/lanes.hpp"
#include "dem/params.hpp"

namespace anomdiff::dem {

// One grain as the kernel sees it (V = double, or a vector lane type for several grains).
template <class V>
struct GrainLanes {
  V x, y, vx, vy, omega, radius;
};

// One evaluated pair {i, j} from i's side: the force on i, the torque on each, and 1 when the
// grains touch, 0 when not.
template <class V>
struct BasicPairForce {
  V fx, fy, torque_first, torque_second, touching;
};

// Sign conventions of dem/contact.hpp: n = (r_i - r_j)/|r_i - r_j|, s = (n_y, -n_x).
template <class V>
[[nodiscard]] inline BasicPairForce<V> pair_force(const ContactParams& c,
                                                  const GrainLanes<V>& i,
                                                  const GrainLanes<V>& j) noexcept {
  const V dx = i.x - j.x;
  const V dy = i.y - j.y;
  const V sum = i.radius + j.radius;
  const V r2 = dx * dx + dy * dy;
  const V on = contact_mask(r2, sum * sum);
  const V r = square_root(r2);
  const V inv = 1.0 / r;
  const V nx = dx * inv, ny = dy * inv;
  const V xi = (sum - r) * on;
  const V dvx = i.vx - j.vx, dvy = i.vy - j.vy;
  const V vn = dvx * nx + dvy * ny;
  const V sx = ny, sy = -nx;
  const V ai = lever_arm(c.lever_arm, i.radius, xi);
  const V aj = lever_arm(c.lever_arm, j.radius, xi);
  const V vs = (dvx * sx + dvy * sy) + (ai * i.omega + aj * j.omega);
  const BasicContactForce<V> f = contact_force(c, xi, vn, vs);
  const V ft = f.tangential * on;
  return {(f.normal * nx + f.tangential * sx) * on, (f.normal * ny + f.tangential * sy) * on,
          torque_arm(c.lever_arm, i.radius, xi) * ft, torque_arm(c.lever_arm, j.radius, xi) * ft,
          on};
}

// What the pair loop stores per pair of the half list: the force on the first grain, the
// torque on each.
struct PairForce {
  double fx, fy, torque_first, torque_second;
};
static_assert(sizeof(PairForce) == 4 * sizeof(double));

// The arrays the pair pass reads (struct of arrays of dem/particles.hpp).
struct PairInputs {
  const double *x, *y, *vx, *vy, *omega, *radius;
  // When every grain has this radius (a monodisperse silo: the default), the vector pass
  // broadcasts it instead of gathering radius[i] for each lane; NaN: radii differ.
  double common_radius = std::numeric_limits<double>::quiet_NaN();
  // The length of the arrays; 0 (unknown) makes the vector pass gather every field.
  std::size_t grains = 0;

  [[nodiscard]] GrainLanes<double> grain(int i) const noexcept {
    return {x[i], y[i], vx[i], vy[i], omega[i], radius[i]};
  }
};

// A grain at rest (a wall grain): its velocity and spin are exactly zero.
[[nodiscard]] inline GrainLanes<double> grain_at_rest(double x, double y, double radius) noexcept {
  return {x, y, 0.0, 0.0, 0.0, radius};
}

// Mobile pair {i, j} of the half list, from i's side.
[[nodiscard]] inline PairForce half_pair_force(const ContactParams& c,
                                               const PairInputs& g,
                                               int i,
                                               int j) noexcept {
  const BasicPairForce<double> f = pair_force(c, g.grain(i), g.grain(j));
  return {f.fx, f.fy, f.torque_first, f.torque_second};
}

}  // namespace anomdiff::dem
