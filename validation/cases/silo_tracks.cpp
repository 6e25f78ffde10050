#include "validation/cases/silo_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "core/errors.hpp"

namespace anomdiff::validation {

stats::TrackSet frame_range(const stats::TrackSet& tracks, long first, long last) {
  stats::TrackSet out;
  out.t0 = tracks.time_of_frame(first);
  out.frame_dt = tracks.frame_dt;
  out.source = tracks.source;
  out.n_frames = std::max(0L, last - first + 1);
  for (const stats::Track& t : tracks.tracks) {
    const long a = std::max(first, t.first_frame);
    const long b = std::min(last, t.last_frame());
    if (b - a + 1 < 2) continue;
    stats::Track cut;
    cut.id = t.id;
    cut.first_frame = a - first;
    const auto from = static_cast<std::ptrdiff_t>(a - t.first_frame);
    const auto to = static_cast<std::ptrdiff_t>(b - t.first_frame + 1);
    cut.x.assign(t.x.begin() + from, t.x.begin() + to);
    cut.y.assign(t.y.begin() + from, t.y.begin() + to);
    out.tracks.push_back(std::move(cut));
  }
  return out;
}

stats::TrackSet every_nth_frame(const stats::TrackSet& tracks, long stride) {
  if (stride < 1) {
    throw InvalidParameter("every_nth_frame", "stride", static_cast<double>(stride),
                           "must be >= 1");
  }
  if (stride == 1) return tracks;
  stats::TrackSet out;
  out.t0 = tracks.t0;
  out.frame_dt = tracks.frame_dt * static_cast<double>(stride);
  out.source = tracks.source;
  out.n_frames = (tracks.n_frames + stride - 1) / stride;
  for (const stats::Track& t : tracks.tracks) {
    // The first grid frame k * stride at or after the track's start.
    const long k0 = (t.first_frame + stride - 1) / stride;
    stats::Track s;
    s.id = t.id;
    s.first_frame = k0;
    for (long f = k0 * stride; f <= t.last_frame(); f += stride) {
      s.x.push_back(t.x[static_cast<std::size_t>(f - t.first_frame)]);
      s.y.push_back(t.y[static_cast<std::size_t>(f - t.first_frame)]);
    }
    if (s.size() >= 2) out.tracks.push_back(std::move(s));
  }
  return out;
}

stats::TrackSet pool_runs(std::span<const stats::TrackSet> runs) {
  if (runs.empty()) throw InvalidParameter("pool_runs", "runs", 0.0, "need at least one run");
  long id_offset = 1;
  for (const stats::TrackSet& r : runs) {
    if (std::abs(r.frame_dt - runs[0].frame_dt) > 1e-9 * runs[0].frame_dt) {
      throw InvalidParameter("pool_runs", "frame_dt", r.frame_dt, "must be the same in every run");
    }
    for (const stats::Track& t : r.tracks) id_offset = std::max(id_offset, t.id + 1);
  }
  stats::TrackSet out;
  out.t0 = runs[0].t0;
  out.frame_dt = runs[0].frame_dt;
  out.source = "pooled runs";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out.n_frames = std::max(out.n_frames, runs[i].n_frames);
    for (stats::Track t : runs[i].tracks) {
      t.id += static_cast<long>(i) * id_offset;
      out.tracks.push_back(std::move(t));
    }
  }
  return out;
}

long remove_flow_profile(stats::TrackSet& tracks, double strip, const WindowBox* window) {
  if (!(strip > 0.0) || !std::isfinite(strip)) {
    throw InvalidParameter("remove_flow_profile", "strip", strip, "must be finite and > 0");
  }
  struct Sum {
    double vx = 0.0, vy = 0.0;
    long n = 0;
  };
  std::map<long, Sum> strips;
  auto index = [strip](double x) { return static_cast<long>(std::floor(x / strip)); };
  for (const stats::Track& t : tracks.tracks) {
    for (std::size_t k = 0; k + 1 < t.x.size(); ++k) {
      if (window != nullptr && !window->contains(t.x[k], t.y[k])) continue;
      Sum& s = strips[index(t.x[k])];
      s.vx += t.x[k + 1] - t.x[k];
      s.vy += t.y[k + 1] - t.y[k];
      ++s.n;
    }
  }
  if (strips.empty()) return 0;  // no step at all: nothing to remove
  auto nearest = [&strips](long i) -> const Sum& {
    auto it = strips.lower_bound(i);
    if (it == strips.end()) return std::prev(it)->second;
    if (it->first == i || it == strips.begin()) return it->second;
    const auto below = std::prev(it);
    return i - below->first <= it->first - i ? below->second : it->second;
  };
  for (stats::Track& t : tracks.tracks) {
    double x = t.x.empty() ? 0.0 : t.x[0], y = t.y.empty() ? 0.0 : t.y[0];
    for (std::size_t k = 0; k + 1 < t.x.size(); ++k) {
      // A strip that no step inside the window crossed (a followed grain beside the window)
      // takes the nearest strip's mean.
      const Sum& s = nearest(index(t.x[k]));
      const double n = static_cast<double>(s.n);
      const double nx = x + (t.x[k + 1] - t.x[k]) - s.vx / n;
      const double ny = y + (t.y[k + 1] - t.y[k]) - s.vy / n;
      t.x[k] = x;
      t.y[k] = y;
      x = nx;
      y = ny;
    }
    if (!t.x.empty()) {
      t.x.back() = x;
      t.y.back() = y;
    }
  }
  return static_cast<long>(strips.size());
}

VelocitySeries vertical_velocity_series(const stats::TrackSet& tracks, double bin) {
  if (!(bin > 0.0)) throw InvalidParameter("vertical_velocity_series", "bin", bin, "must be > 0");
  const double span = tracks.frame_dt * static_cast<double>(std::max(0L, tracks.n_frames - 1));
  const auto bins = static_cast<std::size_t>(std::max(1.0, std::floor(span / bin + 1e-9)));
  std::vector<double> sum(bins, 0.0);
  std::vector<long> count(bins, 0);
  for (const stats::Track& t : tracks.tracks) {
    for (long k = 0; k + 1 < t.size(); ++k) {
      const double time = tracks.frame_dt * static_cast<double>(t.first_frame + k);
      const auto b = static_cast<std::size_t>(time / bin);
      if (b >= bins) continue;
      const auto i = static_cast<std::size_t>(k);
      sum[b] += t.y[i + 1] - t.y[i];
      ++count[b];
    }
  }
  VelocitySeries s;
  for (std::size_t b = 0; b < bins; ++b) {
    s.t_start.push_back(tracks.t0 + bin * static_cast<double>(b));
    s.t_end.push_back(tracks.t0 + bin * static_cast<double>(b + 1));
    s.vy.push_back(count[b] > 0 ? sum[b] / (static_cast<double>(count[b]) * tracks.frame_dt) : 0.0);
    s.steps.push_back(count[b]);
  }
  return s;
}

}  // namespace anomdiff::validation
