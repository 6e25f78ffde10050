#include "stats/drift.hpp"

#include <cmath>
#include <map>
#include <utility>

#include "core/errors.hpp"

namespace anomdiff::stats {

Velocity mean_velocity(const TrackSet& tracks) {
  double sx = 0.0, sy = 0.0;
  double steps = 0.0;
  for (const Track& t : tracks.tracks) {
    if (t.size() < 2) continue;
    // The one-frame displacements of a track telescope to its end-to-end displacement. A
    // coordinate not read (ReadOptions::one_axis) has no drift: 0.
    if (!t.x.empty()) sx += t.x.back() - t.x.front();
    if (!t.y.empty()) sy += t.y.back() - t.y.front();
    steps += static_cast<double>(t.size() - 1);
  }
  if (steps == 0.0) {
    throw InvalidParameter("mean_velocity", "steps", 0.0, "need at least one one-frame step");
  }
  return {sx / (steps * tracks.frame_dt), sy / (steps * tracks.frame_dt)};
}

void remove_global_drift(TrackSet& tracks, Velocity v) {
  for (Track& t : tracks.tracks) {
    const bool x = !t.x.empty(), y = !t.y.empty();  // both, or the one read
    for (std::size_t k = 0; k < static_cast<std::size_t>(t.size()); ++k) {
      const double elapsed =
          tracks.frame_dt * static_cast<double>(t.first_frame + static_cast<long>(k));
      if (x) t.x[k] -= v.vx * elapsed;
      if (y) t.y[k] -= v.vy * elapsed;
    }
  }
}

long remove_local_flow(TrackSet& tracks, double cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    throw InvalidParameter("remove_local_flow", "cell size", cell_size, "must be finite and > 0");
  }
  for (const Track& t : tracks.tracks) {
    if (t.x.size() != t.y.size()) {
      throw InvalidParameter("remove_local_flow", "coordinates of track", static_cast<double>(t.id),
                             "the cells need both x and y (not a read of one axis)");
    }
  }
  using Cell = std::pair<long, long>;
  auto cell_of = [cell_size](double x, double y) {
    return Cell{static_cast<long>(std::floor(x / cell_size)),
                static_cast<long>(std::floor(y / cell_size))};
  };
  struct Sum {
    double dx = 0.0, dy = 0.0, n = 0.0;
  };
  std::map<Cell, Sum> flow;
  for (const Track& t : tracks.tracks) {
    for (std::size_t k = 0; k + 1 < t.x.size(); ++k) {
      Sum& s = flow[cell_of(t.x[k], t.y[k])];
      s.dx += t.x[k + 1] - t.x[k];
      s.dy += t.y[k + 1] - t.y[k];
      s.n += 1.0;
    }
  }
  for (Track& t : tracks.tracks) {
    double cx = t.x.empty() ? 0.0 : t.x[0], cy = t.y.empty() ? 0.0 : t.y[0];
    for (std::size_t k = 0; k + 1 < t.x.size(); ++k) {
      const Sum& s = flow.at(cell_of(t.x[k], t.y[k]));  // uses the uncorrected position
      const double step_x = t.x[k + 1] - t.x[k] - s.dx / s.n;
      const double step_y = t.y[k + 1] - t.y[k] - s.dy / s.n;
      t.x[k] = cx;
      t.y[k] = cy;
      cx += step_x;
      cy += step_y;
    }
    if (!t.x.empty()) {
      t.x.back() = cx;
      t.y.back() = cy;
    }
  }
  return static_cast<long>(flow.size());
}

}  // namespace anomdiff::stats
