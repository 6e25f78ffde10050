#include "stats/sample_collector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "nlde/errors.hpp"
#include "stats/input_error.hpp"

namespace anomdiff::stats::detail {

SampleCollector::SampleCollector(std::string source, const ReadOptions& options)
    : source_(std::move(source)), options_(options) {}

void SampleCollector::add(long id, double t, double x, double y, long line) {
  ++samples_read_;
  first_line_of_time_.try_emplace(t, line);
  auto [it, inserted] = particles_.try_emplace(id);
  Particle& p = it->second;
  if (!inserted) {
    if (t == p.last_t) {
      throw TrajectoryInputError(source_, line,
                                 "duplicated (id, t) = (" + std::to_string(id) + ", " +
                                     format_double(t) + "), first seen at line " +
                                     std::to_string(p.last_line));
    }
    if (t < p.last_t) {
      throw TrajectoryInputError(
          source_, line,
          "time decreases for id " + std::to_string(id) + ": t = " + format_double(t) +
              " after t = " + format_double(p.last_t) + " at line " + std::to_string(p.last_line));
    }
  }
  p.last_t = t;
  p.last_line = line;
  if (options_.window && !options_.window->contains(x, y)) return;
  ++samples_kept_;
  p.t.push_back(t);
  p.x.push_back(x);
  p.y.push_back(y);
}

TrackSet SampleCollector::finish(ReadSummary& summary, long last_line) {
  summary.samples_read = samples_read_;
  summary.samples_kept = samples_kept_;
  if (samples_read_ == 0) {
    throw TrajectoryInputError(source_, last_line, "no data rows (empty file or header only)");
  }
  std::vector<std::pair<double, long>> times(first_line_of_time_.begin(),
                                             first_line_of_time_.end());
  std::sort(times.begin(), times.end());
  if (times.size() < 2) {
    throw TrajectoryInputError(source_, times.front().second,
                               "a single frame (t = " + format_double(times.front().first) +
                                   "): displacements need at least two");
  }
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < times.size(); ++i) {
    spacing = std::min(spacing, times[i].first - times[i - 1].first);
  }
  const double t0 = times.front().first;
  // Frame indices must be integers up to rounding of t0 + k dt in the file's printed digits.
  constexpr double kGridTolerance = 1e-6;
  for (const auto& [t, line] : times) {
    const double k = (t - t0) / spacing;
    if (std::abs(k - std::round(k)) > kGridTolerance) {
      throw TrajectoryInputError(
          source_, line,
          "t = " + format_double(t) +
              " is not on the frame grid t0 + k dt (t0 = " + format_double(t0) +
              ", dt = " + format_double(spacing) + "): the MSD needs a uniform sampling interval");
    }
  }
  if (samples_kept_ == 0) {
    throw TrajectoryInputError(
        source_, last_line,
        "empty window: none of the " + std::to_string(samples_read_) + " samples lies inside it");
  }

  std::vector<long> ids;
  ids.reserve(particles_.size());
  for (const auto& [id, p] : particles_) {
    if (!p.t.empty()) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  summary.particles = static_cast<long>(ids.size());
  if (ids.size() < 2) {
    throw TrajectoryInputError(source_, last_line,
                               "a single particle (id " + std::to_string(ids.front()) +
                                   "): the ensemble averages need at least two");
  }

  TrackSet set;
  set.source = source_;
  set.t0 = t0;
  set.frame_dt = spacing;
  set.n_frames = std::lround((times.back().first - t0) / spacing) + 1;
  const double max_jump_sq = options_.max_jump * options_.max_jump;
  for (long id : ids) {
    Particle& p = particles_[id];
    const std::size_t n = p.t.size();
    std::size_t start = 0;
    auto emit = [&](std::size_t end) {  // samples [start, end)
      if (end - start < 2) {
        ++summary.dropped_short_tracks;
        return;
      }
      Track track;
      track.id = id;
      track.first_frame = std::lround((p.t[start] - t0) / spacing);
      track.x.assign(p.x.begin() + static_cast<long>(start), p.x.begin() + static_cast<long>(end));
      track.y.assign(p.y.begin() + static_cast<long>(start), p.y.begin() + static_cast<long>(end));
      set.tracks.push_back(std::move(track));
    };
    for (std::size_t i = 1; i < n; ++i) {
      const long step = std::lround((p.t[i] - p.t[i - 1]) / spacing);
      const double dx = p.x[i] - p.x[i - 1];
      const double dy = p.y[i] - p.y[i - 1];
      if (step != 1) {
        ++summary.splits_at_gaps;
      } else if (dx * dx + dy * dy > max_jump_sq) {
        ++summary.splits_at_jumps;
      } else {
        continue;
      }
      emit(i);
      start = i;
    }
    emit(n);
    p = Particle{};  // release the memory as we go
  }
  if (set.tracks.size() < 2) {
    throw TrajectoryInputError(source_, last_line,
                               "fewer than two tracks of at least two consecutive frames");
  }
  return set;
}

}  // namespace anomdiff::stats::detail
