// The kernel of the pair pass of dem/forces.cpp: one mobile pair {i, j} of the half list,
// evaluated from i's side, without branches (a quarter of the pairs of a dense pile are out of
// contact, in no pattern a branch predictor could learn). A pair out of contact is evaluated at
// xi = -0 (finite: its distance r >= R_i + R_j > 0) and its result multiplied by 0; in
// contact the factor is 1 and every operation is, in the same order, that of the reference
// pair_force of dem/forces.cpp (Eqs. 1-3 through dem/contact.hpp), so the values agree bit for
// bit. Two pairs at a time with SSE2 (baseline on x86-64; each lane does exactly the scalar
// IEEE operations), one at a time elsewhere.
#pragma once

#include <cmath>

#include "dem/contact.hpp"
#include "dem/params.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace anomdiff::dem {

// One evaluated pair of the half list: the force on the first grain, the torque on each.
struct PairForce {
  double fx, fy, torque_first, torque_second;
};
static_assert(sizeof(PairForce) == 4 * sizeof(double));

// The arrays the pair pass reads (struct of arrays of dem/particles.hpp).
struct PairInputs {
  const double *x, *y, *vx, *vy, *omega, *radius;
};

[[nodiscard]] inline PairForce half_pair_force(const ContactParams& c,
                                               const PairInputs& g,
                                               int i,
                                               int j) noexcept {
  const double dx = g.x[i] - g.x[j];
  const double dy = g.y[i] - g.y[j];
  const double ri = g.radius[i], rj = g.radius[j];
  const double sum = ri + rj;
  const double r2 = dx * dx + dy * dy;
  const double on = r2 < sum * sum ? 1.0 : 0.0;
  const double r = std::sqrt(r2);
  const double inv = 1.0 / r;
  const double nx = dx * inv, ny = dy * inv;
  const double xi = (sum - r) * on;
  const double dvx = g.vx[i] - g.vx[j], dvy = g.vy[i] - g.vy[j];
  const double vn = dvx * nx + dvy * ny;
  const double sx = ny, sy = -nx;
  const double ai = lever_arm(c.lever_arm, ri, xi);
  const double aj = lever_arm(c.lever_arm, rj, xi);
  const double vs = (dvx * sx + dvy * sy) + (ai * g.omega[i] + aj * g.omega[j]);
  const ContactForce f = contact_force(c, xi, vn, vs);
  const double ft = f.tangential * on;
  return {(f.normal * nx + f.tangential * sx) * on, (f.normal * ny + f.tangential * sy) * on,
          torque_arm(c.lever_arm, ri, xi) * ft, torque_arm(c.lever_arm, rj, xi) * ft};
}

#if defined(__SSE2__)
// Pairs {i0, j0} and {i1, j1} into out[0] and out[1]: half_pair_force in two lanes.
// The comments give the scalar operation each line reproduces (dem/contact.hpp).
inline void half_pair_force_x2(const ContactParams& c,
                               const PairInputs& g,
                               int i0,
                               int j0,
                               int i1,
                               int j1,
                               PairForce* out) noexcept {
  auto load = [](const double* a, int l0, int l1) { return _mm_set_pd(a[l1], a[l0]); };
  const __m128d zero = _mm_setzero_pd();
  const __m128d one = _mm_set1_pd(1.0);
  const __m128d half = _mm_set1_pd(0.5);
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d dx = _mm_sub_pd(load(g.x, i0, i1), load(g.x, j0, j1));
  const __m128d dy = _mm_sub_pd(load(g.y, i0, i1), load(g.y, j0, j1));
  const __m128d ri = load(g.radius, i0, i1), rj = load(g.radius, j0, j1);
  const __m128d sum = _mm_add_pd(ri, rj);
  const __m128d r2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
  const __m128d on = _mm_and_pd(_mm_cmplt_pd(r2, _mm_mul_pd(sum, sum)), one);
  const __m128d r = _mm_sqrt_pd(r2);
  const __m128d inv = _mm_div_pd(one, r);
  const __m128d nx = _mm_mul_pd(dx, inv), ny = _mm_mul_pd(dy, inv);
  const __m128d xi = _mm_mul_pd(_mm_sub_pd(sum, r), on);
  const __m128d dvx = _mm_sub_pd(load(g.vx, i0, i1), load(g.vx, j0, j1));
  const __m128d dvy = _mm_sub_pd(load(g.vy, i0, i1), load(g.vy, j0, j1));
  const __m128d vn = _mm_add_pd(_mm_mul_pd(dvx, nx), _mm_mul_pd(dvy, ny));
  const __m128d sx = ny, sy = _mm_xor_pd(nx, sign);  // s = (n_y, -n_x)
  // R - xi/2 (the contact point) or R, by the uniform choice of lever_arm()/torque_arm().
  const __m128d half_xi = _mm_mul_pd(half, xi);
  const __m128d ci = _mm_sub_pd(ri, half_xi), cj = _mm_sub_pd(rj, half_xi);
  const bool contact_lever = c.lever_arm == LeverArm::kContactPoint;
  const bool radius_torque = c.lever_arm == LeverArm::kRadius;
  const __m128d ai = contact_lever ? ci : ri, aj = contact_lever ? cj : rj;
  const __m128d ti = radius_torque ? ri : ci, tj = radius_torque ? rj : cj;
  const __m128d wi = load(g.omega, i0, i1), wj = load(g.omega, j0, j1);
  const __m128d vs = _mm_add_pd(_mm_add_pd(_mm_mul_pd(dvx, sx), _mm_mul_pd(dvy, sy)),
                                _mm_add_pd(_mm_mul_pd(ai, wi), _mm_mul_pd(aj, wj)));
  // fn = k_n xi sqrt(xi) - gamma_n v_n; std::max(fn, 0) = (fn < 0) ? 0 : fn = maxpd(0, fn).
  __m128d fn = _mm_sub_pd(_mm_mul_pd(_mm_mul_pd(_mm_set1_pd(c.kn), xi), _mm_sqrt_pd(xi)),
                          _mm_mul_pd(_mm_set1_pd(c.gamma_n), vn));
  if (c.clamp_normal_force) fn = _mm_max_pd(zero, fn);
  // std::min(a, b) = (b < a) ? b : a = minpd(b, a), a = mu |fn|, b = gamma_s |vs|.
  const __m128d a = _mm_mul_pd(_mm_set1_pd(c.mu), _mm_andnot_pd(sign, fn));
  const __m128d b = _mm_mul_pd(_mm_set1_pd(c.gamma_s), _mm_andnot_pd(sign, vs));
  const __m128d magnitude = _mm_min_pd(b, a);
  // copysign(magnitude, -vs): magnitude's bits without the sign, the sign of -vs.
  const __m128d ftan = _mm_or_pd(_mm_andnot_pd(sign, magnitude), _mm_andnot_pd(vs, sign));
  const __m128d ft = _mm_mul_pd(ftan, on);
  const __m128d fx = _mm_mul_pd(_mm_add_pd(_mm_mul_pd(fn, nx), _mm_mul_pd(ftan, sx)), on);
  const __m128d fy = _mm_mul_pd(_mm_add_pd(_mm_mul_pd(fn, ny), _mm_mul_pd(ftan, sy)), on);
  const __m128d tqi = _mm_mul_pd(ti, ft), tqj = _mm_mul_pd(tj, ft);
  // (fx, fy) and (torque_first, torque_second) are adjacent doubles of a PairForce.
  _mm_storeu_pd(&out[0].fx, _mm_unpacklo_pd(fx, fy));
  _mm_storeu_pd(&out[0].torque_first, _mm_unpacklo_pd(tqi, tqj));
  _mm_storeu_pd(&out[1].fx, _mm_unpackhi_pd(fx, fy));
  _mm_storeu_pd(&out[1].torque_first, _mm_unpackhi_pd(tqi, tqj));
}
#endif

}  // namespace anomdiff::dem
