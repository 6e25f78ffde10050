#include "validation/cases/window_start_msd.hpp"

#include <cmath>
#include <cstddef>
#include <map>
#include <utility>

#include "core/errors.hpp"

namespace anomdiff::validation {

namespace {

double component(const stats::Track& t, stats::Axis axis, std::size_t k) {
  return axis == stats::Axis::kX ? t.x[k] : t.y[k];
}

void check_same_tracks(const stats::TrackSet& raw, const stats::TrackSet& removed) {
  bool same = raw.tracks.size() == removed.tracks.size() && raw.n_frames == removed.n_frames;
  for (std::size_t i = 0; same && i < raw.tracks.size(); ++i) {
    same = raw.tracks[i].first_frame == removed.tracks[i].first_frame &&
           raw.tracks[i].x.size() == removed.tracks[i].x.size();
  }
  if (!same) {
    throw InvalidParameter("window_start_msd", "removed", 0.0,
                           "must hold the same tracks and frames as raw");
  }
}

struct Sums {
  double n = 0.0, sum = 0.0;
};

// Calls visit(track, start index j, strip) for every selected start.
template <class Visit>
void for_each_start(const stats::TrackSet& raw,
                    const StartSelection& starts,
                    bool per_strip,
                    Visit visit) {
  if (starts.stride < 1) {
    throw InvalidParameter("window_start_msd", "stride", static_cast<double>(starts.stride),
                           "must be >= 1");
  }
  if (per_strip && !(starts.strip > 0.0)) {
    throw InvalidParameter("window_start_msd", "strip", starts.strip, "must be > 0");
  }
  for (std::size_t i = 0; i < raw.tracks.size(); ++i) {
    const stats::Track& t = raw.tracks[i];
    // The first selected frame at or after the track's start.
    long f = std::max(starts.first, t.first_frame);
    f += (starts.stride - (f - starts.first) % starts.stride) % starts.stride;
    for (; f <= std::min(starts.last, t.last_frame()); f += starts.stride) {
      const auto j = static_cast<std::size_t>(f - t.first_frame);
      if (!starts.window.contains(t.x[j], t.y[j])) continue;
      const long strip = per_strip ? static_cast<long>(std::floor(t.x[j] / starts.strip)) : 0;
      visit(i, j, f, strip);
    }
  }
}

}  // namespace

const char* flow_removal_name(FlowRemoval removal) noexcept {
  switch (removal) {
    case FlowRemoval::kStripVelocity:
      return "x-strip velocity";
    case FlowRemoval::kWindowMean:
      return "window mean velocity";
    case FlowRemoval::kPerLagStrip:
      return "x-strip mean displacement per lag";
  }
  return "?";
}

WindowStartSums::WindowStartSums(stats::Axis axis,
                                 FlowRemoval removal,
                                 std::vector<long> lags,
                                 const StartSelection& starts)
    : axis_(axis), removal_(removal), lags_(std::move(lags)), starts_(starts) {
  for (std::size_t l = 0; l < lags_.size(); ++l) {
    if (lags_[l] < 1 || (l > 0 && lags_[l] <= lags_[l - 1])) {
      throw InvalidParameter("window_start_msd", "lags", static_cast<double>(lags_[l]),
                             "must be increasing and >= 1");
    }
  }
  eligible_.assign(lags_.size(), 0.0);
}

void WindowStartSums::add(const stats::TrackSet& raw, const stats::TrackSet& removed) {
  check_same_tracks(raw, removed);
  const bool per_strip = removal_ == FlowRemoval::kPerLagStrip;
  const std::size_t n_lags = lags_.size();
  std::size_t current = raw.tracks.size();
  for_each_start(raw, starts_, per_strip, [&](std::size_t i, std::size_t j, long f, long strip) {
    const stats::Track& r = raw.tracks[i];
    if (starts_.window_only && i != current) {  // the end of each sample's stretch inside
      current = i;
      run_end_.assign(r.x.size(), 0);
      std::size_t end = r.x.size();
      for (std::size_t k = r.x.size(); k-- > 0;) {
        if (!starts_.window.contains(r.x[k], r.y[k])) {
          end = k;
          continue;
        }
        run_end_[k] = end;  // one past the stretch's last sample
      }
    }
    std::vector<Sums>& sums = strips_[strip];
    if (sums.empty()) sums.resize(n_lags);
    const stats::Track& m = per_strip ? r : removed.tracks[i];
    const double at_start = component(m, axis_, j);
    const std::size_t limit = starts_.window_only ? run_end_[j] : m.x.size();
    for (std::size_t l = 0; l < n_lags; ++l) {
      if (f + lags_[l] > raw.n_frames - 1) break;  // beyond the run: no information either way
      eligible_[l] += 1.0;
      const auto j2 = j + static_cast<std::size_t>(lags_[l]);
      if (j2 >= limit) continue;  // left the data: exited, or followed no longer
      const double d = component(m, axis_, j2) - at_start;
      Sums& s = sums[l];
      s.n += 1.0;
      s.sum += d;
      s.sum_sq += d * d;
    }
  });
}

void WindowStartSums::add(const WindowStartSums& other) {
  if (other.lags_ != lags_) {
    throw InvalidParameter("WindowStartSums::add", "lags", 0.0, "must be the same");
  }
  for (std::size_t l = 0; l < lags_.size(); ++l) eligible_[l] += other.eligible_[l];
  for (const auto& [strip, theirs] : other.strips_) {
    std::vector<Sums>& mine = strips_[strip];
    if (mine.empty()) mine.resize(lags_.size());
    for (std::size_t l = 0; l < lags_.size(); ++l) {
      mine[l].n += theirs[l].n;
      mine[l].sum += theirs[l].sum;
      mine[l].sum_sq += theirs[l].sum_sq;
    }
  }
}

WindowStartCurve WindowStartSums::curve(double frame_dt) const {
  const bool per_strip = removal_ == FlowRemoval::kPerLagStrip;
  WindowStartCurve out;
  stats::MsdCurve& c = out.curve;
  c.kind = stats::MsdKind::kTimeAveraged;
  c.axis = axis_;
  for (std::size_t l = 0; l < lags_.size(); ++l) {
    double n = 0.0, sum = 0.0, sq = 0.0, dof = 0.0;
    for (const auto& [strip, sums] : strips_) {
      const Sums& s = sums[l];
      if (s.n < 1.0) continue;
      n += s.n;
      sum += s.sum;
      // Within-strip sum of squares about the strip's mean at this lag (an unbiased pooled
      // variance: n - 1 degrees of freedom per strip), or about 0.
      sq += per_strip ? s.sum_sq - s.sum * s.sum / s.n : s.sum_sq;
      dof += per_strip ? s.n - 1.0 : s.n;
    }
    if (!(dof > 0.0)) continue;
    c.lags.push_back(lags_[l]);
    c.tau.push_back(frame_dt * static_cast<double>(lags_[l]));
    c.msd.push_back(std::max(0.0, sq) / dof);
    c.pairs.push_back(n);
    c.mean_displacement.push_back(sum / n);
    out.survival.push_back(eligible_[l] > 0.0 ? n / eligible_[l] : 0.0);
  }
  if (c.lags.empty()) {
    throw InvalidParameter("window_start_msd", "pairs", 0.0,
                           "no displacement starts inside the window at these lags");
  }
  return out;
}

WindowStartCurve window_start_msd(const stats::TrackSet& raw,
                                  const stats::TrackSet& removed,
                                  stats::Axis axis,
                                  FlowRemoval removal,
                                  const StartSelection& starts,
                                  std::span<const long> lags) {
  WindowStartSums sums(axis, removal, std::vector<long>(lags.begin(), lags.end()), starts);
  sums.add(raw, removed);
  return sums.curve(raw.frame_dt);
}

std::vector<double> window_start_displacements(const stats::TrackSet& raw,
                                               const stats::TrackSet& removed,
                                               stats::Axis axis,
                                               FlowRemoval removal,
                                               const StartSelection& starts,
                                               long lag) {
  check_same_tracks(raw, removed);
  if (lag < 1) {
    throw InvalidParameter("window_start_displacements", "lag", static_cast<double>(lag),
                           "must be >= 1");
  }
  const bool per_strip = removal == FlowRemoval::kPerLagStrip;
  std::vector<double> d;
  std::vector<long> strip_of;
  std::map<long, Sums> strips;
  for_each_start(raw, starts, per_strip, [&](std::size_t i, std::size_t j, long, long strip) {
    const stats::Track& m = per_strip ? raw.tracks[i] : removed.tracks[i];
    const auto j2 = j + static_cast<std::size_t>(lag);
    if (j2 >= m.x.size()) return;
    d.push_back(component(m, axis, j2) - component(m, axis, j));
    strip_of.push_back(strip);
    Sums& s = strips[strip];
    s.n += 1.0;
    s.sum += d.back();
  });
  if (per_strip) {
    for (std::size_t k = 0; k < d.size(); ++k) {
      const Sums& s = strips[strip_of[k]];
      d[k] -= s.sum / s.n;
    }
  }
  return d;
}

void remove_window_mean(stats::TrackSet& tracks, const WindowBox& window) {
  double vx = 0.0, vy = 0.0, n = 0.0;
  for (const stats::Track& t : tracks.tracks) {
    for (std::size_t k = 0; k + 1 < t.x.size(); ++k) {
      if (!window.contains(t.x[k], t.y[k])) continue;
      vx += t.x[k + 1] - t.x[k];
      vy += t.y[k + 1] - t.y[k];
      n += 1.0;
    }
  }
  if (!(n > 0.0)) {
    throw InvalidParameter("remove_window_mean", "steps", 0.0, "no step starts inside the window");
  }
  vx /= n;
  vy /= n;
  for (stats::Track& t : tracks.tracks) {
    for (std::size_t k = 0; k < t.x.size(); ++k) {
      t.x[k] -= vx * static_cast<double>(k);
      t.y[k] -= vy * static_cast<double>(k);
    }
  }
}

stats::TrackSet remove_mean_displacement_per_lag(const stats::TrackSet& tracks,
                                                 long reference,
                                                 double cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) {
    throw InvalidParameter("remove_mean_displacement_per_lag", "cell", cell,
                           "must be finite and > 0");
  }
  stats::TrackSet out;
  out.t0 = tracks.t0;
  out.frame_dt = tracks.frame_dt;
  out.source = tracks.source;
  out.n_frames = tracks.n_frames;
  std::vector<std::pair<long, long>> cell_of;  // the cell at the reference
  for (const stats::Track& t : tracks.tracks) {
    if (reference < t.first_frame || reference > t.last_frame()) continue;
    out.tracks.push_back(t);
    const auto j = static_cast<std::size_t>(reference - t.first_frame);
    cell_of.emplace_back(static_cast<long>(std::floor(t.x[j] / cell)),
                         static_cast<long>(std::floor(t.y[j] / cell)));
  }
  // Per cell and frame offset from the reference: the sums of the displacements.
  std::map<std::pair<long, long>, std::vector<std::pair<double, double>>> sx;
  std::map<std::pair<long, long>, std::vector<double>> count;
  auto grow = [](auto& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
  };
  for (std::size_t i = 0; i < out.tracks.size(); ++i) {
    const stats::Track& t = out.tracks[i];
    const auto j0 = static_cast<std::size_t>(reference - t.first_frame);
    const std::size_t len = t.x.size() - j0;
    auto& x = sx[cell_of[i]];
    auto& n = count[cell_of[i]];
    grow(x, len);
    grow(n, len);
    for (std::size_t k = 0; k < len; ++k) {
      x[k].first += t.x[j0 + k] - t.x[j0];
      x[k].second += t.y[j0 + k] - t.y[j0];
      n[k] += 1.0;
    }
  }
  for (std::size_t i = 0; i < out.tracks.size(); ++i) {
    stats::Track& t = out.tracks[i];
    const auto j0 = static_cast<std::size_t>(reference - t.first_frame);
    const auto& x = sx[cell_of[i]];
    const auto& n = count[cell_of[i]];
    for (std::size_t k = 1; j0 + k < t.x.size(); ++k) {
      t.x[j0 + k] -= x[k].first / n[k];
      t.y[j0 + k] -= x[k].second / n[k];
    }
  }
  return out;
}

}  // namespace anomdiff::validation
