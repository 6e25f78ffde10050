// Operations on the tracks of silo runs that the claims need and stats/ does not provide:
// cutting a time range out of a TrackSet, sampling every k-th frame, pooling runs, and the
// mean vertical velocity of the tracked grains against time.
#pragma once

#include <span>
#include <vector>

#include "stats/trajectory.hpp"

namespace anomdiff::validation {

// The trajectory window of a run (summary.json "trajectory_window"): the samples inside it start
// the displacements of the claims (validation/cases/window_start_msd.hpp).
struct WindowBox {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  [[nodiscard]] bool contains(double x, double y) const noexcept {
    return x >= x0 && x < x1 && y >= y0 && y < y1;
  }
};

// The samples of frames [first, last] (inclusive), re-based so that `first` becomes frame 0
// (t0 moves accordingly); tracks left with fewer than two frames are dropped.
[[nodiscard]] stats::TrackSet frame_range(const stats::TrackSet& tracks, long first, long last);

// Every `stride`-th frame of the grid (frames 0, stride, 2 stride, ...): frame_dt *= stride.
// Throws InvalidParameter for stride < 1.
[[nodiscard]] stats::TrackSet every_nth_frame(const stats::TrackSet& tracks, long stride);

// The tracks of independent runs on the same frame grid in one set (ids made distinct:
// id + run * id_offset, id_offset above every id seen). Throws InvalidParameter for an empty
// list or runs whose frame_dt differ.
[[nodiscard]] stats::TrackSet pool_runs(std::span<const stats::TrackSet> runs);

// Removes the mean flow as a function of x: v_s = the mean one-frame velocity (both components)
// of the steps that start in vertical strip s = floor(x / strip), over every height and time;
// each track is re-integrated without it, x'_{k+1} = x'_k + (x_{k+1} - x_k) - v_s(x_k) dt
// (stats::remove_local_flow's scheme, with strips for cells). The silo's profile varies mainly
// across x (Eq. 6); square cells of a few d would hold so few grains that each grain's own
// motion is a sizeable part of its cell's mean and would be subtracted from itself. With a
// `window`, only the steps that start inside it define the strips' means (grains followed beyond
// the window move faster below it; their steps would bias the window's profile); every step has
// its strip's mean removed. Returns the number of strips. Throws InvalidParameter for strip <= 0.
long remove_flow_profile(stats::TrackSet& tracks, double strip, const WindowBox* window = nullptr);

// The mean vertical velocity of the tracked grains in consecutive time bins of length `bin`
// from frame 0: v_b = sum of one-frame steps y_{k+1} - y_k starting in bin b / (count * dt).
struct VelocitySeries {
  std::vector<double> t_start, t_end, vy;
  std::vector<long> steps;
};
[[nodiscard]] VelocitySeries vertical_velocity_series(const stats::TrackSet& tracks, double bin);

}  // namespace anomdiff::validation
