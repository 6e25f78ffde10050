#include "stats/sample_collector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/errors.hpp"
#include "stats/input_error.hpp"

namespace anomdiff::stats::detail {

namespace {

// Ids below this many table entries beyond 16 per particle use the table (4 bytes an entry:
// at most a few MiB wasted on sparse ids before the hash map takes over).
constexpr std::size_t kDenseSlack = std::size_t{1} << 20;
// Two steps belong to one run when they differ by at most this fraction: far below the grid
// tolerance (1e-6 of a frame), so every step of a run rounds to the same number of frames.
constexpr double kRunTolerance = 1e-9;

}  // namespace

SampleCollector::SampleCollector(std::string source, const ReadOptions& options)
    : source_(std::move(source)), options_(options) {}

SampleCollector::Particle& SampleCollector::particle(long id) {
  if (id >= 0) {
    const auto index = static_cast<std::size_t>(id);
    if (index < dense_slot_.size() && dense_slot_[index] != 0) {
      return particles_[dense_slot_[index] - 1];
    }
  }
  if (!sparse_slot_.empty()) {
    const auto it = sparse_slot_.find(id);
    if (it != sparse_slot_.end()) return particles_[it->second];
  }
  // A new particle.
  const auto slot = static_cast<std::uint32_t>(particles_.size());
  Particle& p = particles_.emplace_back();
  p.id = id;
  const auto index = static_cast<std::size_t>(id);
  if (id >= 0 && index >= dense_slot_.size() &&
      index < 16 * (particles_.size() + 1) + kDenseSlack) {
    dense_slot_.resize(std::max(index + 1, 2 * dense_slot_.size()), 0);
    // Ids that had to go to the map before the table reached them move into it.
    for (auto it = sparse_slot_.begin(); it != sparse_slot_.end();) {
      if (it->first >= 0 && static_cast<std::size_t>(it->first) < dense_slot_.size()) {
        dense_slot_[static_cast<std::size_t>(it->first)] = it->second + 1;
        it = sparse_slot_.erase(it);
      } else {
        ++it;
      }
    }
  }
  if (id >= 0 && index < dense_slot_.size()) {
    dense_slot_[index] = slot + 1;
  } else {
    sparse_slot_.emplace(id, slot);
  }
  return p;
}

void SampleCollector::keep(Particle& p, double t, double x, double y) {
  const std::size_t k = p.samples();
  if (k == p.capacity()) {
    // Sized once from the reader's hint; without one, doubled while the data are small, then
    // grown by a quarter so that large inputs waste at most that on spare capacity.
    constexpr std::size_t kSmall = std::size_t{1} << 24;
    std::size_t capacity = 0;
    if (k < expected_per_particle_) {
      capacity = expected_per_particle_;
    } else if (expected_per_particle_ > 0) {
      capacity = k + std::max<std::size_t>(16, k / 16);  // the hint fell short: a little more
    } else if (static_cast<std::size_t>(samples_kept_) < kSmall) {
      capacity = std::max<std::size_t>(16, 2 * k);
    } else {
      capacity = k + std::max<std::size_t>(16, k / 4);
    }
    if (keeps(Axis::kX)) p.x.reserve(capacity);
    if (keeps(Axis::kY)) p.y.reserve(capacity);
  }
  if (k == 0) {
    p.runs.push_back(Run{0, t, 0.0, 0.0});
  } else {
    const double step = t - p.last_kept_t;
    Run& r = p.runs.back();
    if (r.step == 0.0 && k - r.begin == 1) {
      r.step = step;
    } else if (!(std::abs(step - r.step) <= kRunTolerance * r.step)) {
      p.runs.push_back(Run{k, t, 0.0, step});
    }
  }
  p.last_kept_t = t;
  if (keeps(Axis::kX)) p.x.push_back(x);
  if (keeps(Axis::kY)) p.y.push_back(y);
}

void SampleCollector::add(long id, double t, double x, double y, long line) {
  ++samples_read_;
  // --mpp: positions in the file's units (pixels) times the length per unit (microns), before
  // the window and the jump limit, which are in the scaled units (trackpy's emsd(mpp=...)).
  x *= options_.length_scale;
  y *= options_.length_scale;
  if (!any_time_ || t != last_time_) {
    first_line_of_time_.try_emplace(t, line);
    last_time_ = t;
    any_time_ = true;
    if (stream_ != nullptr) stream_->time(t, line);
  }
  Particle& p = particle(id);
  if (p.seen) {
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
  p.seen = true;
  p.last_t = t;
  p.last_line = line;
  if (options_.window && !options_.window->contains(x, y)) return;
  ++samples_kept_;
  if (stream_ != nullptr) {
    stream_->take(static_cast<std::uint32_t>(&p - particles_.data()), x, y, line);
    return;
  }
  keep(p, t, x, y);
}

void SampleCollector::finish_stream(ReadSummary& summary, long last_line) const {
  summary.samples_read = samples_read_;
  summary.samples_kept = samples_kept_;
  if (samples_read_ == 0) {
    throw TrajectoryInputError(source_, last_line, "no data rows (empty file or header only)");
  }
  if (samples_kept_ == 0) {
    throw TrajectoryInputError(
        source_, last_line,
        "empty window: none of the " + std::to_string(samples_read_) + " samples lies inside it");
  }
}

SampleCollector::FrameGrid SampleCollector::frame_grid() const {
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
  return {t0, spacing, std::lround((times.back().first - t0) / spacing) + 1};
}

std::vector<std::pair<long, std::uint32_t>> SampleCollector::particles_in_id_order() const {
  std::vector<std::pair<long, std::uint32_t>> order;  // (id, slot) of particles with samples
  order.reserve(particles_.size());
  for (std::size_t s = 0; s < particles_.size(); ++s) {
    if (particles_[s].samples() > 0) order.emplace_back(particles_[s].id, s);
  }
  std::sort(order.begin(), order.end());
  return order;
}

void SampleCollector::track_starts(const Particle& p,
                                   double spacing,
                                   ReadSummary& summary,
                                   std::vector<std::size_t>& starts) const {
  const double max_jump_sq = options_.max_jump * options_.max_jump;
  const bool check_jumps = std::isfinite(options_.max_jump);  // both coordinates kept then
  const std::size_t n = p.samples();
  // Where tracks start: at sample 0 and at every gap or jump, in the order of the samples.
  starts.assign(1, 0);
  auto split_at = [&](std::size_t i, double step) {
    if (std::lround(step / spacing) != 1) {
      ++summary.splits_at_gaps;
    } else if (check_jumps) {
      const double dx = p.x[i] - p.x[i - 1];
      const double dy = p.y[i] - p.y[i - 1];
      if (!(dx * dx + dy * dy > max_jump_sq)) return;
      ++summary.splits_at_jumps;
    } else {
      return;
    }
    starts.push_back(i);
  };
  for (std::size_t r = 0; r < p.runs.size(); ++r) {
    const Run& run = p.runs[r];
    const std::size_t end = r + 1 < p.runs.size() ? p.runs[r + 1].begin : n;
    if (run.begin > 0) split_at(run.begin, run.step_in);
    if (end - run.begin < 2 || (std::lround(run.step / spacing) == 1 && !check_jumps)) continue;
    for (std::size_t i = run.begin + 1; i < end; ++i) split_at(i, run.step);
  }
  starts.push_back(n);
}

void SampleCollector::append_tracks(Particle& p,
                                    const std::vector<std::size_t>& starts,
                                    const FrameGrid& grid,
                                    ReadSummary& summary,
                                    TrackSet& set) {
  const std::size_t n = p.samples();
  std::size_t run = 0;
  for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
    const std::size_t begin = starts[k], end = starts[k + 1];
    if (end - begin < 2) {
      ++summary.dropped_short_tracks;
      continue;
    }
    while (run + 1 < p.runs.size() && p.runs[run + 1].begin <= begin) ++run;
    const Run& r = p.runs[run];
    const double t_begin = r.t_begin + static_cast<double>(begin - r.begin) * r.step;
    Track track;
    track.id = p.id;
    track.first_frame = std::lround((t_begin - grid.t0) / grid.spacing);
    if (begin == 0 && end == n) {
      // The usual case: the whole particle, without a copy (unless a hint left it with more
      // than an eighth of spare capacity: then returned, at the cost of one track's copy).
      if (p.capacity() > n + n / 8) {
        p.x.shrink_to_fit();
        p.y.shrink_to_fit();
      }
      track.x = std::move(p.x);
      track.y = std::move(p.y);
    } else {
      // The kept coordinates (ReadOptions::one_axis: one of them).
      auto slice = [&](const std::vector<double>& from, std::vector<double>& to) {
        if (!from.empty()) {
          to.assign(from.begin() + static_cast<long>(begin), from.begin() + static_cast<long>(end));
        }
      };
      slice(p.x, track.x);
      slice(p.y, track.y);
    }
    set.tracks.push_back(std::move(track));
  }
}

TrackSet SampleCollector::finish(ReadSummary& summary, long last_line) {
  summary.samples_read = samples_read_;
  summary.samples_kept = samples_kept_;
  if (samples_read_ == 0) {
    throw TrajectoryInputError(source_, last_line, "no data rows (empty file or header only)");
  }
  const FrameGrid grid = frame_grid();
  if (samples_kept_ == 0) {
    throw TrajectoryInputError(
        source_, last_line,
        "empty window: none of the " + std::to_string(samples_read_) + " samples lies inside it");
  }
  first_line_of_time_ = {};
  dense_slot_ = {};
  sparse_slot_ = {};

  const std::vector<std::pair<long, std::uint32_t>> order = particles_in_id_order();
  summary.particles = static_cast<long>(order.size());
  if (order.size() < 2) {
    throw TrajectoryInputError(source_, last_line,
                               "a single particle (id " + std::to_string(order.front().first) +
                                   "): the ensemble averages need at least two");
  }
  TrackSet set;
  set.source = source_;
  set.t0 = grid.t0;
  set.frame_dt = grid.spacing;
  set.n_frames = grid.n_frames;
  set.tracks.reserve(order.size());
  std::vector<std::size_t> starts;
  for (const auto& [id, slot] : order) {
    Particle& p = particles_[slot];
    track_starts(p, grid.spacing, summary, starts);
    append_tracks(p, starts, grid, summary, set);
    p = Particle{};  // release the memory as we go
  }
  particles_ = {};
  if (set.tracks.size() < 2) {
    throw TrajectoryInputError(source_, last_line,
                               "fewer than two tracks of at least two consecutive frames");
  }
  return set;
}

}  // namespace anomdiff::stats::detail
