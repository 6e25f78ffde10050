#include "dem/forces.hpp"

#include <cmath>
#include <span>

#include "dem/contact.hpp"

namespace anomdiff::dem {

namespace {

struct PairResult {
  double fx, fy, torque;  // on grain i
  double ft, xi;          // F_t and the overlap, for the torque on j
};

// One contact seen from grain i: j has position (xj, yj), velocity (vxj, vyj), spin wj,
// radius rj. Returns false when the grains do not touch.
inline bool pair_force(const ContactParams& c,
                       double xi_,
                       double yi,
                       double vxi,
                       double vyi,
                       double wi,
                       double ri,
                       double xj,
                       double yj,
                       double vxj,
                       double vyj,
                       double wj,
                       double rj,
                       PairResult& out) noexcept {
  const double dx = xi_ - xj;
  const double dy = yi - yj;
  const double sum = ri + rj;
  const double r2 = dx * dx + dy * dy;
  if (r2 >= sum * sum) return false;
  const double r = std::sqrt(r2);
  const double inv = 1.0 / r;
  const double nx = dx * inv, ny = dy * inv;
  const double xi = sum - r;
  const double dvx = vxi - vxj, dvy = vyi - vyj;
  const double vn = dvx * nx + dvy * ny;
  const double sx = ny, sy = -nx;  // s = (n_y, -n_x), dem/contact.hpp
  const double ai = lever_arm(c.lever_arm, ri, xi);
  const double aj = lever_arm(c.lever_arm, rj, xi);
  const double vs = (dvx * sx + dvy * sy) + (ai * wi + aj * wj);
  const ContactForce f = contact_force(c, xi, vn, vs);
  out.fx = f.normal * nx + f.tangential * sx;
  out.fy = f.normal * ny + f.tangential * sy;
  out.torque = torque_arm(c.lever_arm, ri, xi) * f.tangential;
  out.ft = f.tangential;
  out.xi = xi;
  return true;
}

void forces_impl(const ContactParams& c,
                 Particles& p,
                 const WallGrains& w,
                 const NeighborList& list,
                 PairForces& scratch,
                 bool kick,
                 double dt,
                 double gravity) {
  const std::size_t n = p.size();
  const std::size_t pairs = list.pair_count();
  scratch.resize(pairs);
  PairForce* pf = scratch.data();
  const int* first = list.pair_first().data();
  const int* second = list.pair_second().data();
  const double* x = p.x.data();
  const double* y = p.y.data();
  const double* vx = p.vx.data();
  const double* vy = p.vy.data();
  const double* om = p.omega.data();
  const double* rad = p.radius.data();
  const double* wx = w.x.data();
  const double* wy = w.y.data();
  const double* wr = w.radius.data();
  double* fx = p.fx.data();
  double* fy = p.fy.data();
  double* tq = p.torque.data();
  double* kvx = p.vx.data();
  double* kvy = p.vy.data();
  double* kom = p.omega.data();
  const double* im = p.inv_mass.data();
  const double* ii = p.inv_inertia.data();
  const double h = 0.5 * dt;
  const ContactParams cp = c;  // a local copy: the stores to pf cannot alias it
  const PairInputs in{x, y, vx, vy, om, rad};
#pragma omp parallel
  {
    // Blocks of two pairs (dem/pair_kernel.hpp); the last block may hold one.
#pragma omp for schedule(static)
    for (std::size_t b = 0; b < (pairs + 1) / 2; ++b) {
      const std::size_t k = 2 * b;
#if defined(__SSE2__)
      if (k + 1 < pairs) {
        half_pair_force_x2(cp, in, first[k], second[k], first[k + 1], second[k + 1], pf + k);
        continue;
      }
#endif
      pf[k] = half_pair_force(cp, in, first[k], second[k]);
      if (k + 1 < pairs) pf[k + 1] = half_pair_force(cp, in, first[k + 1], second[k + 1]);
    }
    // (implicit barrier: every pair is evaluated before any grain sums)
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double sfx = 0.0, sfy = 0.0, stq = 0.0;
      const std::span<const int> index = list.mobile_pair_index(i);
      const int lower = list.lower_count(i);
      const int count = static_cast<int>(index.size());
      for (int m = 0; m < lower; ++m) {  // j < i: i is the pair's second grain
        const PairForce& f = pf[index[m]];
        sfx -= f.fx;
        sfy -= f.fy;
        stq += f.torque_second;
      }
      for (int m = lower; m < count; ++m) {  // j > i: i is the first
        const PairForce& f = pf[index[m]];
        sfx += f.fx;
        sfy += f.fy;
        stq += f.torque_first;
      }
      PairResult pr;
      for (int j : list.wall_neighbors(i)) {
        if (pair_force(c, x[i], y[i], vx[i], vy[i], om[i], rad[i], wx[j], wy[j], 0.0, 0.0, 0.0,
                       wr[j], pr)) {
          sfx += pr.fx;
          sfy += pr.fy;
          stq += pr.torque;
        }
      }
      fx[i] = sfx;
      fy[i] = sfy;
      tq[i] = stq;
      if (kick) {  // half_kick, dem/integrator.cpp, operation for operation
        kvx[i] += h * (fx[i] * im[i]);
        kvy[i] += h * (fy[i] * im[i] - gravity);
        kom[i] += h * (tq[i] * ii[i]);
      }
    }
  }
}

}  // namespace

void compute_forces(const ContactParams& c,
                    Particles& p,
                    const WallGrains& w,
                    const NeighborList& list,
                    PairForces& scratch) {
  forces_impl(c, p, w, list, scratch, false, 0.0, 0.0);
}

void compute_forces(const ContactParams& c,
                    Particles& p,
                    const WallGrains& w,
                    const NeighborList& list) {
  PairForces scratch;
  compute_forces(c, p, w, list, scratch);
}

void compute_forces_and_half_kick(const ContactParams& c,
                                  Particles& p,
                                  const WallGrains& w,
                                  const NeighborList& list,
                                  PairForces& scratch,
                                  double dt,
                                  double gravity) {
  forces_impl(c, p, w, list, scratch, true, dt, gravity);
}

void compute_forces_brute_force(const ContactParams& c, Particles& p, const WallGrains& w) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    double sfx = 0.0, sfy = 0.0, stq = 0.0;
    PairResult pr;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      if (pair_force(c, p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i], p.radius[i], p.x[j], p.y[j],
                     p.vx[j], p.vy[j], p.omega[j], p.radius[j], pr)) {
        sfx += pr.fx;
        sfy += pr.fy;
        stq += pr.torque;
      }
    }
    for (std::size_t j = 0; j < w.size(); ++j) {
      if (pair_force(c, p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i], p.radius[i], w.x[j], w.y[j],
                     0.0, 0.0, 0.0, w.radius[j], pr)) {
        sfx += pr.fx;
        sfy += pr.fy;
        stq += pr.torque;
      }
    }
    p.fx[i] = sfx;
    p.fy[i] = sfy;
    p.torque[i] = stq;
  }
}

WallLoad wall_load(const ContactParams& c,
                   const Particles& p,
                   const WallGrains& w,
                   const NeighborList& list) {
  WallLoad load;
  PairResult pr;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int j : list.wall_neighbors(i)) {
      if (pair_force(c, p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i], p.radius[i], w.x[j], w.y[j],
                     0.0, 0.0, 0.0, w.radius[j], pr)) {
        const auto g = static_cast<std::size_t>(w.group[j]);
        load.fx[g] -= pr.fx;  // reaction on the wall grain
        load.fy[g] -= pr.fy;
      }
    }
  }
  return load;
}

double elastic_energy(const ContactParams& c, const Particles& p, const WallGrains& w) {
  double u = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double xi = p.radius[i] + p.radius[j] - std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]);
      u += contact_energy(c, xi);
    }
    for (std::size_t j = 0; j < w.size(); ++j) {
      const double xi = p.radius[i] + w.radius[j] - std::hypot(p.x[i] - w.x[j], p.y[i] - w.y[j]);
      u += contact_energy(c, xi);
    }
  }
  return u;
}

}  // namespace anomdiff::dem
