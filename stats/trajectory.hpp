// Particle trajectories on a uniform frame grid, as the analyses consume them.
//
// A Track is one particle's uninterrupted run of consecutive frames: the readers split a
// particle's record at every gap (missing frames, leaving the window, id reuse after a pause)
// and at every jump longer than ReadOptions::max_jump, so several tracks may share an id.
// Only the in-plane components x and y are kept (the analyses are per axis, in 2D as in the
// seed paper); a z column is parsed, validated and ignored.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace anomdiff::stats {

enum class Axis { kX = 0, kY = 1 };
inline constexpr Axis kAxes[] = {Axis::kX, Axis::kY};
[[nodiscard]] inline const char* axis_name(Axis a) noexcept { return a == Axis::kX ? "x" : "y"; }

struct Track {
  long id = 0;           // the particle id in the file
  long first_frame = 0;  // index of the first sample on the TrackSet's frame grid
  std::vector<double> x;
  std::vector<double> y;

  // Samples: x's and y's count, or the one that is not empty (a read of one coordinate,
  // ReadOptions::one_axis).
  [[nodiscard]] long size() const noexcept {
    return static_cast<long>(x.empty() ? y.size() : x.size());
  }
  [[nodiscard]] long last_frame() const noexcept { return first_frame + size() - 1; }
  [[nodiscard]] const std::vector<double>& component(Axis a) const noexcept {
    return a == Axis::kX ? x : y;
  }
  [[nodiscard]] std::vector<double>& component(Axis a) noexcept { return a == Axis::kX ? x : y; }
};

struct TrackSet {
  std::vector<Track> tracks;  // each of at least two frames
  double t0 = 0.0;            // time of frame 0
  double frame_dt = 1.0;      // time between consecutive frames (> 0)
  long n_frames = 0;          // frames on the grid, first to last time seen
  std::string source;         // file name, for messages

  [[nodiscard]] double time_of_frame(long k) const noexcept {
    return t0 + frame_dt * static_cast<double>(k);
  }
  [[nodiscard]] std::size_t sample_count() const noexcept {
    std::size_t n = 0;
    for (const Track& t : tracks) n += static_cast<std::size_t>(t.size());
    return n;
  }
};

}  // namespace anomdiff::stats
