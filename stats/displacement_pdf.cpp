#include "stats/displacement_pdf.hpp"

#include <cmath>
#include <numeric>
#include <utility>

#include "core/errors.hpp"

namespace anomdiff::stats {

std::vector<double> displacements(const TrackSet& tracks,
                                  Axis axis,
                                  const MsdOptions& msd,
                                  long lag) {
  std::vector<double> d;
  displacements(tracks, axis, msd, lag, d);
  return d;
}

void displacements(
    const TrackSet& tracks, Axis axis, const MsdOptions& msd, long lag, std::vector<double>& d) {
  validate(msd);
  if (lag < 1)
    throw InvalidParameter("displacements", "lag", static_cast<double>(lag), "must be >= 1 frame");
  const long r = msd.reference_frame;
  // Counted first and reserved: growing by push_back copied the 10^5-10^6 time-averaged
  // windows ~20 times over and touched fresh pages each time (17 ms of a 1000 x 500 fit).
  std::size_t count = 0;
  for (const Track& t : tracks.tracks) {
    if (msd.kind == MsdKind::kAging) {
      count += t.first_frame <= r && t.last_frame() >= r + lag ? 1 : 0;
    } else if (t.size() > lag) {
      count += static_cast<std::size_t>(t.size() - lag);
    }
  }
  d.clear();
  d.reserve(count);
  for (const Track& t : tracks.tracks) {
    const std::vector<double>& x = t.component(axis);
    if (msd.kind == MsdKind::kAging) {
      if (t.first_frame > r || t.last_frame() < r + lag) continue;
      const auto i0 = static_cast<std::size_t>(r - t.first_frame);
      d.push_back(x[i0 + static_cast<std::size_t>(lag)] - x[i0]);
    } else {
      for (std::size_t k = 0; k + static_cast<std::size_t>(lag) < x.size(); ++k) {
        d.push_back(x[k + static_cast<std::size_t>(lag)] - x[k]);
      }
    }
  }
}

namespace {

// The sample's mean and its sd (n - 1), checked as normalise_by_sd promises.
std::pair<double, double> mean_and_sd(std::span<const double> v) {
  if (v.size() < 2)
    throw InvalidParameter("normalise_by_sd", "values", static_cast<double>(v.size()), "need >= 2");
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / (n - 1.0));
  if (!(sd > 0.0))
    throw InvalidParameter("normalise_by_sd", "standard deviation", sd, "must be > 0");
  return {mean, sd};
}

}  // namespace

std::vector<double> normalise_by_sd(std::span<const double> v) {
  return normalise_by_sd(std::vector<double>(v.begin(), v.end()));
}

std::vector<double> normalise_by_sd(std::vector<double>&& v) {
  const auto [mean, sd] = mean_and_sd(v);
  for (double& x : v) x = (x - mean) / sd;
  return std::move(v);
}

namespace {

Histogram finish(Histogram h, double norm_factor) {
  const std::size_t bins = h.counts.size();
  h.centre.resize(bins);
  h.density.resize(bins);
  h.density_err.resize(bins);
  for (std::size_t b = 0; b < bins; ++b) {
    const double lo = h.edges[b], hi = h.edges[b + 1];
    h.centre[b] = h.logarithmic ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
    const double scale = 1.0 / (norm_factor * static_cast<double>(h.total) * (hi - lo));
    h.density[b] = static_cast<double>(h.counts[b]) * scale;
    h.density_err[b] = std::sqrt(static_cast<double>(h.counts[b])) * scale;
  }
  return h;
}

}  // namespace

Histogram linear_histogram(std::span<const double> v, int bins, double lo, double hi) {
  if (bins < 1) throw InvalidParameter("linear_histogram", "bins", bins, "must be >= 1");
  if (!(hi > lo)) throw InvalidParameter("linear_histogram", "hi", hi, "must be > lo");
  Histogram h;
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  for (int b = 0; b <= bins; ++b) h.edges.push_back(lo + (hi - lo) * b / bins);
  h.total = static_cast<long>(v.size());
  for (double x : v) {
    if (!(x >= lo && x <= hi)) continue;
    const auto b = std::min<long>(static_cast<long>((x - lo) / (hi - lo) * bins), bins - 1);
    ++h.counts[static_cast<std::size_t>(b)];
  }
  return finish(std::move(h), 1.0);
}

Histogram log_histogram(std::span<const double> v, int bins, double lo, double hi) {
  if (bins < 1) throw InvalidParameter("log_histogram", "bins", bins, "must be >= 1");
  if (!(lo > 0.0)) throw InvalidParameter("log_histogram", "lo", lo, "must be > 0");
  if (!(hi > lo)) throw InvalidParameter("log_histogram", "hi", hi, "must be > lo");
  Histogram h;
  h.logarithmic = true;
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  const double l0 = std::log(lo), l1 = std::log(hi);
  for (int b = 0; b <= bins; ++b) h.edges.push_back(std::exp(l0 + (l1 - l0) * b / bins));
  h.edges.front() = lo;
  h.edges.back() = hi;
  h.total = static_cast<long>(v.size());
  for (double x : v) {
    const double a = std::abs(x);
    if (!(a >= lo && a <= hi)) continue;
    const auto b =
        std::min<long>(static_cast<long>((std::log(a) - l0) / (l1 - l0) * bins), bins - 1);
    ++h.counts[static_cast<std::size_t>(b)];
  }
  return finish(std::move(h), 2.0);
}

}  // namespace anomdiff::stats
