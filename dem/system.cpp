#include "dem/system.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "dem/loop_team.hpp"
#include "dem/pair_loop.hpp"

namespace anomdiff::dem {

void System::refresh_forces() {
  if (list.needs_rebuild(particles)) list.build(particles, walls);
  compute_forces(contact, particles, walls, list, pair_forces);
}

void System::kick(bool then_drift, std::span<const std::int32_t> watched) {
  const bool stale = drift_displacement2_ == kUnknown
                         ? list.needs_rebuild(particles)
                         : list.needs_rebuild(particles.size(), drift_displacement2_);
  drift_displacement2_ = kUnknown;
  if (stale) list.build(particles, walls);
  // F(t + dt), then the integrator's second half kick of each grain in the same pass.
  if (!then_drift) {
    for_each_contact_force(contact, particles, walls, list, pair_forces,
                           HalfKick(particles, dt, gravity));
    return;
  }
  // ... and the next step's first half kick and drift of each block of grains right after its
  // second half kick, each thread keeping what its drift measured in a line of its own.
  constexpr std::size_t kLine = 64 / sizeof(DriftExtent);  // extents per cache line
  // One slot per thread of the team that runs the pair loop (dem/loop_team.hpp).
  thread_extents_.assign(kLine * loop_team().threads(), DriftExtent{});
  watched_.clear();
  for (const std::int32_t g : watched) {  // the list is this kick's: its neighbours are final
    watched_.push_back(g);
    for (const int j : list.mobile_neighbors(static_cast<std::size_t>(g))) watched_.push_back(j);
  }
  std::sort(watched_.begin(), watched_.end());
  watched_.erase(std::unique(watched_.begin(), watched_.end()), watched_.end());
  after_kick_.resize(watched_.size());
  KickThenDrift action(particles, dt, gravity, list.built_x(), list.built_y(),
                       thread_extents_.data(), kLine);
  action.watch(watched_, after_kick_.data());
  for_each_contact_force(contact, particles, walls, list, pair_forces, action);
  DriftExtent all;  // max and min are exact in any order: nothing depends on the threads
  for (std::size_t t = 0; t < thread_extents_.size(); t += kLine) {
    all = both(all, thread_extents_[t]);
  }
  drift_displacement2_ =
      action.measures() ? all.max_displacement2 : std::numeric_limits<double>::infinity();
  lowest_y_ = all.lowest_y;
  drifted_ = true;
}

GrainMotion System::motion_after_kick(std::size_t i) const {
  if (!drifted_) return {particles.x[i], particles.y[i], particles.vx[i], particles.vy[i]};
  const auto at = std::lower_bound(watched_.begin(), watched_.end(), static_cast<int>(i));
  if (at == watched_.end() || *at != static_cast<int>(i)) {
    throw std::logic_error("System::motion_after_kick: grain " + std::to_string(i) +
                           " was not watched by the last kick");
  }
  return after_kick_[static_cast<std::size_t>(at - watched_.begin())];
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
