#include "dem/system.hpp"

#include "dem/pair_loop.hpp"

namespace anomdiff::dem {

void System::refresh_forces() {
  if (list.needs_rebuild(particles)) list.build(particles, walls);
  compute_forces(contact, particles, walls, list, pair_forces);
}

void System::kick() {
  const bool stale = drift_displacement2_ == kUnknown
                         ? list.needs_rebuild(particles)
                         : list.needs_rebuild(particles.size(), drift_displacement2_);
  drift_displacement2_ = kUnknown;
  if (stale) list.build(particles, walls);
  // F(t + dt), then the integrator's second half kick of each grain in the same pass.
  for_each_contact_force(contact, particles, walls, list, pair_forces,
                         HalfKick(particles, dt, gravity));
}

double System::kinetic_energy() const {
  const Particles& p = particles;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e += 0.5 * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) / p.inv_mass[i] +
         0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
  }
  return e;
}

}  // namespace anomdiff::dem
