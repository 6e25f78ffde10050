#include "dem/forces.hpp"

#include <cmath>

#include "dem/contact.hpp"
#include "dem/pair_kernel.hpp"

namespace anomdiff::dem {

namespace {

GrainLanes<double> mobile_grain(const Particles& p, std::size_t i) {
  return {p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i], p.radius[i]};
}

GrainLanes<double> wall_grain(const WallGrains& w, std::size_t j) {
  return grain_at_rest(w.x[j], w.y[j], w.radius[j]);
}

}  // namespace

void compute_forces(const ContactParams& c,
                    Particles& p,
                    const WallGrains& w,
                    const NeighborList& list,
                    PairForces& scratch) {
  for_each_contact_force(c, p, w, list, scratch, NoFinish{});
}

void compute_forces(const ContactParams& c,
                    Particles& p,
                    const WallGrains& w,
                    const NeighborList& list) {
  PairForces scratch;
  compute_forces(c, p, w, list, scratch);
}

void compute_forces_brute_force(const ContactParams& c, Particles& p, const WallGrains& w) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    double sfx = 0.0, sfy = 0.0, stq = 0.0;
    const GrainLanes<double> gi = mobile_grain(p, i);
    auto add = [&](const GrainLanes<double>& gj) {
      const BasicPairForce<double> f = pair_force(c, gi, gj);
      if (f.touching == 0.0) return;
      sfx += f.fx;
      sfy += f.fy;
      stq += f.torque_first;
    };
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i) add(mobile_grain(p, j));
    }
    for (std::size_t j = 0; j < w.size(); ++j) add(wall_grain(w, j));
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
  for (std::size_t i = 0; i < p.size(); ++i) {
    const GrainLanes<double> gi = mobile_grain(p, i);
    for (int j : list.wall_neighbors(i)) {
      const BasicPairForce<double> f = pair_force(c, gi, wall_grain(w, j));
      if (f.touching == 0.0) continue;
      const auto g = static_cast<std::size_t>(w.group[j]);
      load.fx[g] -= f.fx;  // reaction on the wall grain
      load.fy[g] -= f.fy;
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
