// The grains, the walls, the neighbour list and the contact law, stepped in the order of
// dem/integrator.hpp: drift() (first half kick and the drift), then whatever changes the set
// of grains (outflow, reinsertion), then kick() (list check, forces at t + dt, second half
// kick). The integrator never calls the force law: this is the only place that orders them.
#pragma once

#include "dem/forces.hpp"
#include "dem/integrator.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/params.hpp"
#include "dem/particles.hpp"

namespace anomdiff::dem {

struct System {
  ContactParams contact;
  double dt = 1.25e-4;   // [tau]
  double gravity = 1.0;  // [g]
  Particles particles;
  WallGrains walls;
  NeighborList list{0.25};
  PairForces pair_forces;  // scratch of the force loop (no state: not checkpointed)

  // Forces for the current state (before the first step, or after a change of the walls).
  void refresh_forces();
  void drift() {
    drift_displacement2_ =
        half_kick_and_drift(particles, dt, gravity, list.built_x(), list.built_y());
  }
  // Whoever moves, adds or removes grains between drift() and kick() says so (the largest
  // displacement the drift measured no longer holds): the list is checked anew.
  void grains_changed() noexcept { drift_displacement2_ = kUnknown; }
  void kick();
  void step() {
    drift();
    kick();
  }
  // Total kinetic energy, translational + rotational [m g d]. Serial: a fixed summation order.
  [[nodiscard]] double kinetic_energy() const;

 private:
  static constexpr double kUnknown = -1.0;
  double drift_displacement2_ = kUnknown;  // since the list's build, as of the last drift()
};

}  // namespace anomdiff::dem
