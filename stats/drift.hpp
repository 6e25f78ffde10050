// Removal of the mean flow before the MSD, as the seed paper subtracts "the corresponding
// component of the mean flow velocity" from the vertical displacements.
//
//   global:  v = sum of all one-frame displacements / (their number * dt), per component;
//            x_k -> x_k - v (t_k - t0).
//   local:   the plane is cut into square cells of side L; v_c is the mean one-frame velocity
//            of the steps that start in cell c; each track is re-integrated with the local
//            flow taken out of every step: x'_{k+1} = x'_k + (x_{k+1} - x_k) - v_c(x_k) dt.
//            A coarse-grained Eulerian mean flow, for silos whose flow is faster at the centre.
#pragma once

#include "stats/trajectory.hpp"

namespace anomdiff::stats {

struct Velocity {
  double vx = 0.0;
  double vy = 0.0;
};

// Throws InvalidParameter if the set has no step (every track has a single frame).
[[nodiscard]] Velocity mean_velocity(const TrackSet& tracks);
void remove_global_drift(TrackSet& tracks, Velocity v);
// Returns the number of cells used. Throws InvalidParameter for cell_size <= 0.
long remove_local_flow(TrackSet& tracks, double cell_size);

}  // namespace anomdiff::stats
