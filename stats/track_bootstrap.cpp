#include "stats/track_bootstrap.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "core/errors.hpp"
#include "stats/anomalous_exponent.hpp"
#include "stats/displacement_pdf.hpp"
#include "stats/qgaussian_fit.hpp"
#include "stats/worker_pool.hpp"

namespace anomdiff::stats {

double hill_tail_index(std::span<const double> values, std::size_t k) {
  std::vector<double> v;
  for (double x : values) {
    if (x > 0.0 && std::isfinite(x)) v.push_back(x);
  }
  if (k < 1 || v.size() < k + 1) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end(), std::greater<>());
  const double threshold = v[k];
  double sum = 0.0;
  for (std::size_t i = 0; i < k; ++i) sum += std::log(v[i] / threshold);
  return sum > 0.0 ? static_cast<double>(k) / sum : std::numeric_limits<double>::infinity();
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One track's share of the data: its row of the per-track MSD matrix (-1: it does not cover
// every fitted lag) and its displacements [first, first + count).
struct Cluster {
  Eigen::Index row = -1;
  std::size_t first = 0, count = 0;
};

std::vector<Cluster> clusters_of(const TrackBootstrapInput& in) {
  const long r = in.msd.reference_frame;
  const long max_lag = *std::max_element(in.lags.begin(), in.lags.end());
  const long lag = in.displacement_lag;
  std::vector<Cluster> out;
  Eigen::Index row = 0;
  std::size_t offset = 0;
  // The same coverage rules as per_track_msd and displacements (stats/msd.cpp,
  // stats/displacement_pdf.cpp); the totals are checked against what they returned.
  for (const Track& t : in.tracks->tracks) {
    Cluster c;
    if (in.msd.kind == MsdKind::kAging) {
      if (t.first_frame <= r && t.last_frame() >= r + max_lag) c.row = row++;
      if (t.first_frame <= r && t.last_frame() >= r + lag) c.count = 1;
    } else {
      if (t.size() > max_lag) c.row = row++;
      c.count = static_cast<std::size_t>(std::max(0L, t.size() - lag));
    }
    c.first = offset;
    offset += c.count;
    if (c.row >= 0 || c.count > 0) out.push_back(c);
  }
  if (row != in.rows->rows() || offset != in.displacements.size()) {
    throw std::logic_error("bootstrap_tracks: the MSD rows (" + std::to_string(in.rows->rows()) +
                           ") or displacements (" + std::to_string(in.displacements.size()) +
                           ") do not come from these tracks (" + std::to_string(row) + ", " +
                           std::to_string(offset) + ")");
  }
  return out;
}

// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): a stream per (seed, kind, resample) that costs
// nothing to start, unlike a seeded Mersenne twister (312 words per resample).
class IndexStream {
 public:
  IndexStream(std::uint64_t seed, std::uint64_t stream, std::uint64_t b)
      : state_(seed ^ (stream * 0x9E3779B97F4A7C15ULL) ^ (b * 0xD1B54A32D192ED03ULL)) {
    (void)next();
  }
  // Uniform on 0..n-1 from the top 53 bits (bias below 2^-53 n, negligible).
  std::size_t draw(std::size_t n) {
    const double u = static_cast<double>(next() >> 11) * 0x1.0p-53;
    return std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
  }

 private:
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

// Linear interpolation between order statistics of sorted v at probability p.
double quantile_sorted(const std::vector<double>& v, double p) {
  const double h = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double covariance(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2) return kNaN;
  const double n = static_cast<double>(a.size());
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - ma) * (b[i] - mb);
  return s / (n - 1.0);
}

double variance(const std::vector<double>& a) { return covariance(a, a); }

std::vector<double> log_taus(const TrackBootstrapInput& in) {
  std::vector<double> l;
  for (long lag : in.lags) l.push_back(std::log(static_cast<double>(lag) * in.tracks->frame_dt));
  return l;
}

// Each resample b writes only its own slot and draws from its own stream, so the results do not
// depend on the pool's thread count.
void bootstrap_gamma(const TrackBootstrapInput& in,
                     const TrackBootstrapOptions& o,
                     detail::WorkerPool& pool,
                     TrackBootstrap& out) {
  const Eigen::MatrixXd& rows = *in.rows;
  const auto n = static_cast<std::size_t>(rows.rows());
  if (n < 2 || o.gamma_resamples < 2) {
    out.message += "gamma: too few tracks or resamples for an interval; ";
    return;
  }
  // Tail of the squared displacements at the shortest lag, where it is heaviest.
  const auto shortest =
      static_cast<Eigen::Index>(std::min_element(in.lags.begin(), in.lags.end()) - in.lags.begin());
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = rows(static_cast<Eigen::Index>(i), shortest);
  const std::size_t k =
      std::max<std::size_t>(10, static_cast<std::size_t>(std::sqrt(static_cast<double>(n))));
  out.tail_index = hill_tail_index(y, k);
  // Too few values for Hill's estimate: the light-tailed rate (stated in the message). An
  // estimate <= 1 (sd ~ alpha/sqrt(k): it happens at alpha = 3/2) gives the rate 0, the
  // subsamples' spread unscaled, the widest the data allow.
  const double alpha = std::isfinite(out.tail_index) ? std::min(out.tail_index, 2.0) : 2.0;
  if (std::isnan(out.tail_index)) out.message += "gamma: too few tracks for a tail index; ";
  if (out.tail_index <= 1.0) {
    out.message +=
        "gamma: the squared displacements' tail index is <= 1 (Hill): the MSD may "
        "not exist, the interval is the widest; ";
  }
  out.rate = std::max(0.0, 1.0 - 1.0 / alpha);
  const auto m = std::min(
      n, std::max<std::size_t>(
             5, static_cast<std::size_t>(std::ceil(std::pow(static_cast<double>(n), 2.0 / 3.0)))));
  out.gamma_subsample = static_cast<long>(m);
  const std::vector<double> l = log_taus(in);
  const double shrink = std::pow(static_cast<double>(m) / static_cast<double>(n), out.rate);
  std::vector<double> d(static_cast<std::size_t>(o.gamma_resamples), kNaN);
  pool.run(static_cast<std::size_t>(o.gamma_resamples), [&](std::size_t b) {
    IndexStream rng(o.seed, 2, static_cast<std::uint64_t>(b));
    std::vector<Eigen::Index> pick(m);
    for (Eigen::Index& i : pick) i = static_cast<Eigen::Index>(rng.draw(n));
    d[b] = shrink * (exponent_of_rows(rows, pick, l) - in.gamma);
  });
  d.erase(std::remove_if(d.begin(), d.end(), [](double v) { return !std::isfinite(v); }), d.end());
  out.gamma_resamples = static_cast<int>(d.size());
  if (d.size() < static_cast<std::size_t>(o.gamma_resamples) * 9 / 10) {
    out.message += "gamma: more than 10% of the resamples gave no gamma; ";
    return;
  }
  std::sort(d.begin(), d.end());
  out.gamma_low = in.gamma - quantile_sorted(d, 0.5 + 0.5 * o.level);
  out.gamma_high = in.gamma - quantile_sorted(d, 0.5 - 0.5 * o.level);
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * o.level);
  out.gamma_err = (out.gamma_high - out.gamma_low) / (2.0 * z);
  out.gamma_valid = out.gamma_err > 0.0;
}

void bootstrap_q(const TrackBootstrapInput& in,
                 const std::vector<Cluster>& clusters,
                 const TrackBootstrapOptions& o,
                 detail::WorkerPool& pool,
                 TrackBootstrap& out) {
  if (!in.fit_q || o.q_resamples < 2) {
    out.message += "q: no track resamples; ";
    return;
  }
  const std::size_t n = clusters.size();
  const double per_track = static_cast<double>(in.displacements.size()) / static_cast<double>(n);
  // At least kMinTracks tracks per resample (or all), so that the subsample's spread is
  // itself an estimate from many independent clusters.
  constexpr std::size_t kMinTracks = 50;
  const auto m = std::clamp<std::size_t>(
      static_cast<std::size_t>(static_cast<double>(o.max_q_values) / per_track),
      std::min(n, kMinTracks), n);
  out.q_subsample = static_cast<long>(m);
  const std::vector<double> l = log_taus(in);
  QFitOptions qo;
  qo.threads = 1;  // the resamples run in parallel instead
  qo.goodness_of_fit = false;
  std::vector<double> qs(static_cast<std::size_t>(o.q_resamples), kNaN);
  std::vector<double> gs(qs.size(), kNaN);
  pool.run(static_cast<std::size_t>(o.q_resamples), [&](std::size_t b) {
    IndexStream rng(o.seed, 1, static_cast<std::uint64_t>(b));
    std::vector<double> x;
    std::vector<Eigen::Index> rows;
    for (std::size_t i = 0; i < m; ++i) {
      const Cluster& c = clusters[rng.draw(n)];
      x.insert(x.end(), in.displacements.begin() + static_cast<long>(c.first),
               in.displacements.begin() + static_cast<long>(c.first + c.count));
      if (c.row >= 0) rows.push_back(c.row);
    }
    try {
      const std::vector<double> u = normalise_by_sd(x);
      const QRefit r = refit_qgaussian_ml(u, in.q_start, qo);
      if (r.converged) qs[b] = r.theta(0);
    } catch (const std::exception&) {
      // Too few or identical displacements in this resample: counted as a failure below.
    }
    gs[b] = exponent_of_rows(*in.rows, rows, l);
  });
  std::vector<double> good, pair_g, pair_q;
  for (std::size_t b = 0; b < qs.size(); ++b) {
    if (!std::isfinite(qs[b])) {
      ++out.q_failed;
      continue;
    }
    good.push_back(qs[b]);
    if (std::isfinite(gs[b])) {
      pair_g.push_back(gs[b]);
      pair_q.push_back(qs[b]);
    }
  }
  out.q_resamples = static_cast<int>(good.size());
  if (good.size() < 2 || out.q_failed * 10 > o.q_resamples) {
    out.message += "q: " + std::to_string(out.q_failed) + " of " + std::to_string(o.q_resamples) +
                   " track resamples did not converge; ";
    return;
  }
  // A resample of m tracks has n/m times the variance of one of n (sqrt(n) rate): rescaled.
  out.q_err = std::sqrt(variance(good) * static_cast<double>(m) / static_cast<double>(n));
  out.q_valid = out.q_err > 0.0;
  // Over the resamples that gave both. gamma's spread here is the n-out-of-n one, whose scale
  // (not this correlation) heavy tails make too small; the link uses the m-out-of-n scale.
  const double vg = variance(pair_g), vq = variance(pair_q);
  if (pair_g.size() >= 3 && vg > 0.0 && vq > 0.0) {
    out.gamma_q_correlation =
        std::clamp(covariance(pair_g, pair_q) / std::sqrt(vg * vq), -1.0, 1.0);
  }
}

}  // namespace

void validate(const TrackBootstrapOptions& o) {
  if (o.q_resamples < 0) {
    throw InvalidParameter("TrackBootstrapOptions", "q_resamples", o.q_resamples, "must be >= 0");
  }
  if (o.gamma_resamples < 0) {
    throw InvalidParameter("TrackBootstrapOptions", "gamma_resamples", o.gamma_resamples,
                           "must be >= 0");
  }
  if (!(o.level > 0.0 && o.level < 1.0)) {
    throw InvalidParameter("TrackBootstrapOptions", "level", o.level, "must be in (0, 1)");
  }
  if (o.max_q_values < 1) {
    throw InvalidParameter("TrackBootstrapOptions", "max_q_values", 0.0, "must be >= 1");
  }
}

TrackBootstrap bootstrap_tracks(const TrackBootstrapInput& in, const TrackBootstrapOptions& o) {
  validate(o);
  if (in.tracks == nullptr || in.rows == nullptr || in.lags.empty()) {
    throw std::logic_error("bootstrap_tracks: tracks, rows and lags are required");
  }
  const std::vector<Cluster> clusters = clusters_of(in);
  TrackBootstrap out;
  detail::WorkerPool pool(core::resolve_thread_count(o.threads));
  bootstrap_gamma(in, o, pool, out);
  bootstrap_q(in, clusters, o, pool, out);
  if (out.message.size() >= 2) out.message.resize(out.message.size() - 2);  // the last "; "
  return out;
}

}  // namespace anomdiff::stats
