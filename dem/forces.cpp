#include "dem/forces.hpp"

#include <cmath>

#include "dem/contact.hpp"

namespace anomdiff::dem {

namespace {

struct PairResult {
  double fx, fy, torque;  // on grain i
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
  return true;
}

}  // namespace

void compute_forces(const ContactParams& c,
                    Particles& p,
                    const WallGrains& w,
                    const NeighborList& list) {
  const std::size_t n = p.size();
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
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double sfx = 0.0, sfy = 0.0, stq = 0.0;
    PairResult pr;
    for (int j : list.mobile_neighbors(i)) {
      if (pair_force(c, x[i], y[i], vx[i], vy[i], om[i], rad[i], x[j], y[j], vx[j], vy[j], om[j],
                     rad[j], pr)) {
        sfx += pr.fx;
        sfy += pr.fy;
        stq += pr.torque;
      }
    }
    for (int j : list.wall_neighbors(i)) {
      if (pair_force(c, x[i], y[i], vx[i], vy[i], om[i], rad[i], wx[j], wy[j], 0.0, 0.0, 0.0, wr[j],
                     pr)) {
        sfx += pr.fx;
        sfy += pr.fy;
        stq += pr.torque;
      }
    }
    fx[i] = sfx;
    fy[i] = sfy;
    tq[i] = stq;
  }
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
