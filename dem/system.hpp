// The grains, the walls, the neighbour list and the contact law, stepped in the order of
// dem/integrator.hpp: drift() (first half kick and the drift), then whatever changes the set
// of grains (outflow, reinsertion), then kick() (list check, forces at t + dt, second half
// kick). The integrator never calls the force law: this is the only place that orders them.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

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
  // The first half kick and the drift; nothing when kick(true) already did them.
  void drift() {
    if (drifted_) {
      drifted_ = false;
      return;
    }
    const DriftExtent e =
        half_kick_and_drift(particles, dt, gravity, list.built_x(), list.built_y());
    drift_displacement2_ = e.max_displacement2;
    lowest_y_ = e.lowest_y;
  }
  // The lowest grain's height after the last drift() (+inf for no grains), NaN when unknown
  // (a NaN height, or grains changed since): a check for grains below a height can skip its
  // pass when this is not below it.
  [[nodiscard]] double lowest_y() const noexcept { return lowest_y_; }
  // Whoever moves, adds or removes grains between drift() and kick() says so (the largest
  // displacement the drift measured no longer holds): the list is checked anew.
  void grains_changed() noexcept {
    drift_displacement2_ = kUnknown;
    lowest_y_ = std::numeric_limits<double>::quiet_NaN();
  }
  // Forces at t + dt and the second half kick. With then_drift, also the next step's first
  // half kick and drift, grain by grain in the same pass while its lines are in cache (the
  // same operations in the same order as kick() then drift(), so the same bits): for a caller
  // that does not look at the grains between the two, and the next drift() does nothing.
  // `watched` grains (with then_drift) and their neighbours in the list are recorded between
  // the kick and the drift: motion_after_kick() gives them until the next drift().
  void kick(bool then_drift = false, std::span<const std::int32_t> watched = {});
  void step() {
    drift();
    kick();
  }
  // True between kick(true) and the drift() it stands for: the grains are half a step further
  // than the step count says, and must not be observed or saved.
  [[nodiscard]] bool mid_step() const noexcept { return drifted_; }
  // Grain i's position and velocity at the end of the last kick: the particles' own, or, mid
  // step, what kick(true, watched) recorded for a watched grain or a neighbour of one
  // (std::logic_error for another grain).
  [[nodiscard]] GrainMotion motion_after_kick(std::size_t i) const;
  // Total kinetic energy, translational + rotational [m g d]. Serial: a fixed summation order.
  [[nodiscard]] double kinetic_energy() const;

 private:
  static constexpr double kUnknown = -1.0;
  double drift_displacement2_ = kUnknown;  // since the list's build, as of the last drift()
  bool drifted_ = false;                   // kick(true) did the next drift()
  double lowest_y_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<DriftExtent> thread_extents_;  // kick(true)'s per thread, a cache line each
  std::vector<int> watched_;                 // kick(true)'s recorded grains, ascending
  std::vector<GrainMotion> after_kick_;      // and their motion after the kick
};

}  // namespace anomdiff::dem
