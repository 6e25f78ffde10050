// The stateless contact law of the seed paper, Eqs. (1)-(3). Pure, noexcept, no allocation:
// the pair loop (dem/forces.hpp) owns the geometry and calls this with scalars.
//
//   F_n = k_n xi^{3/2} - gamma_n v_n                           (Eq. 1)
//   F_t = -min(mu |F_n|, gamma_s |v_s|) sign(v_s)               (Eq. 2)
//   v_s = rdot_ij . s + a_i omega_i + a_j omega_j              (Eq. 3, a = d/2 in the paper)
//
// Sign conventions (2D, z out of the plane): n = (r_i - r_j)/|r_i - r_j| points from j to i;
// xi = R_i + R_j - |r_i - r_j| > 0 is the overlap; v_n = (v_i - v_j) . n (> 0 when separating);
// s = (n_y, -n_x), which makes the rotational part of v_s enter with a + sign as in Eq. (3).
// The force on i is F_n n + F_t s; the torque on i (and on j) is a F_t (z component), so that
// F_t v_s <= 0: the tangential force only dissipates.
#pragma once

#include <cmath>

#include "dem/lanes.hpp"
#include "dem/params.hpp"

namespace anomdiff::dem {

// V = double or a vector lane type (dem/lanes.hpp, dem/pair_pass.cpp): one formula for the
// scalar and the SIMD pair kernel.
template <class V>
struct BasicContactForce {
  V normal;      // along n, on grain i [m g]
  V tangential;  // along s, on grain i [m g]
};
using ContactForce = BasicContactForce<double>;

// Eq. (1) as printed; with p.clamp_normal_force F_n is clamped at 0 (no attraction at the end
// of a contact): docs/interpretations.md "DEM: attractive normal force".
template <class V>
[[nodiscard]] inline BasicContactForce<V> contact_force(const ContactParams& p,
                                                        V xi,
                                                        V vn,
                                                        V vs) noexcept {
  V fn = p.kn * xi * square_root(xi) - p.gamma_n * vn;
  if (p.clamp_normal_force) fn = clamp_below_zero(fn);
  const V magnitude_t = smaller(p.mu * magnitude(fn), p.gamma_s * magnitude(vs));
  // -magnitude sign(vs) without a branch. vs = +-0 gives magnitude = +0, so F_t = -+0: no
  // tangential force (sign(0) = 0), as in LAMMPS's vrel == 0 branch. (The sign of a zero never
  // shows: every force sum starts at +0, and +0 + -0 = +0.)
  const V ft = copysign_of_minus(magnitude_t, vs);
  return {fn, ft};
}

// Elastic energy of one contact, U(xi) = (2/5) k_n xi^{5/2}, so that -dU/d(|r|) = k_n xi^{3/2}.
[[nodiscard]] inline double contact_energy(const ContactParams& p, double xi) noexcept {
  return xi > 0.0 ? 0.4 * p.kn * xi * xi * std::sqrt(xi) : 0.0;
}

// The lever arm a of a grain of radius R in a contact of overlap xi, in v_s (Eq. 3) and in
// the torque a F_t (docs/interpretations.md "DEM: lever arm"). With the same arm in both,
// F_t v_s <= 0 exactly: the tangential force only dissipates.
template <class V>
[[nodiscard]] inline V lever_arm(LeverArm arm, V radius, V xi) noexcept {
  return arm == LeverArm::kContactPoint ? radius - 0.5 * xi : radius;
}
template <class V>
[[nodiscard]] inline V torque_arm(LeverArm arm, V radius, V xi) noexcept {
  return arm == LeverArm::kRadius ? radius : radius - 0.5 * xi;
}

}  // namespace anomdiff::dem
