#include "stats/msd.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <thread>

#include "core/errors.hpp"
#include "stats/fft_autocorrelation.hpp"
#include "stats/worker_pool.hpp"

namespace anomdiff::stats {

const char* msd_kind_name(MsdKind kind) noexcept {
  return kind == MsdKind::kAging ? "aging" : "time-averaged";
}

namespace {

// Partial sums of one block of tracks. The blocks are fixed (kBlocks, by track index) and are
// reduced in order, so the result does not depend on the number of threads.
constexpr std::size_t kBlocks = 64;

struct PartialSums {
  std::vector<double> s1, pairs, displacement;
  std::map<std::size_t, std::vector<double>> power;  // per padded length
};

// sum_{k<N-m} (a_{k+m}^2 + a_k^2) for m = 0..max_lag, by the recursion
// S1(0) = 2 sum a^2, S1(m) = S1(m-1) - a_{m-1}^2 - a_{N-m}^2.
void add_s1(std::span<const double> a, long max_lag, std::span<double> s1) {
  const long n = static_cast<long>(a.size());
  double s = 0.0;
  for (double v : a) s += 2.0 * v * v;
  for (long m = 0; m <= max_lag && m < n; ++m) {
    if (m > 0) {
      const double lo = a[static_cast<std::size_t>(m - 1)];
      const double hi = a[static_cast<std::size_t>(n - m)];
      s -= lo * lo + hi * hi;
    }
    s1[static_cast<std::size_t>(m)] += s;
  }
}

std::vector<double> centred(std::span<const double> x) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  std::vector<double> a(x.begin(), x.end());
  for (double& v : a) v -= mean;
  return a;
}

// squares = false: only the pairs and the mean displacement (no FFT), as mean_displacement().
MsdCurve time_averaged(const TrackSet& set, Axis axis, const MsdOptions& options, bool squares) {
  long longest = 0;
  for (const Track& t : set.tracks) longest = std::max(longest, t.size());
  long max_lag = longest - 1;
  if (options.max_lag > 0) max_lag = std::min(max_lag, options.max_lag);
  if (max_lag < 1) {
    throw InvalidParameter("compute_msd", "longest track (frames)", static_cast<double>(longest),
                           "must be >= 2 for a time-averaged MSD");
  }
  const std::size_t lags = static_cast<std::size_t>(max_lag) + 1;
  const std::size_t n_tracks = set.tracks.size();
  std::vector<PartialSums> blocks(kBlocks);
  auto work = [&](std::size_t first_block, std::size_t stride) {
    detail::Autocorrelator fft;
    for (std::size_t b = first_block; b < kBlocks; b += stride) {
      PartialSums& p = blocks[b];
      p.s1.assign(lags, 0.0);
      p.pairs.assign(lags, 0.0);
      p.displacement.assign(lags, 0.0);
      const std::size_t begin = n_tracks * b / kBlocks, end = n_tracks * (b + 1) / kBlocks;
      for (std::size_t i = begin; i < end; ++i) {
        const std::vector<double>& x = set.tracks[i].component(axis);
        const std::vector<double> a = centred(x);
        if (squares) {
          const std::size_t nfft = detail::padded_length(a.size());
          auto& power = p.power[nfft];
          if (power.empty()) power.assign(nfft / 2 + 1, 0.0);
          fft.add_power_spectrum(a, nfft, power);
          add_s1(a, max_lag, p.s1);
        }
        // sum_{k<N-m} (x_{k+m} - x_k) = sum_{k>=m} a_k - sum_{k<N-m} a_k, from prefix sums.
        const long n = static_cast<long>(a.size());
        std::vector<double> prefix(a.size() + 1, 0.0);
        for (std::size_t k = 0; k < a.size(); ++k) prefix[k + 1] = prefix[k] + a[k];
        for (long m = 1; m <= max_lag && m < n; ++m) {
          const auto um = static_cast<std::size_t>(m);
          p.pairs[um] += static_cast<double>(n - m);
          p.displacement[um] += (prefix[a.size()] - prefix[um]) - prefix[a.size() - um];
        }
      }
    }
  };
  const int threads =
      std::min<int>(core::resolve_thread_count(options.threads), static_cast<int>(kBlocks));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
  work(0, static_cast<std::size_t>(threads));
  for (std::thread& t : pool) t.join();

  std::vector<double> s1(lags, 0.0), pairs(lags, 0.0), displacement(lags, 0.0), corr(lags, 0.0);
  std::map<std::size_t, std::vector<double>> power;
  for (const PartialSums& p : blocks) {
    for (std::size_t m = 0; m < lags; ++m) {
      s1[m] += p.s1[m];
      pairs[m] += p.pairs[m];
      displacement[m] += p.displacement[m];
    }
    for (const auto& [nfft, spectrum] : p.power) {
      auto& total = power[nfft];
      if (total.empty()) total.assign(spectrum.size(), 0.0);
      for (std::size_t k = 0; k < spectrum.size(); ++k) total[k] += spectrum[k];
    }
  }
  detail::Autocorrelator fft;
  std::vector<double> buffer;
  for (const auto& [nfft, spectrum] : power) {
    buffer.assign(std::min(lags, nfft / 2), 0.0);
    fft.correlation_from_power(spectrum, nfft, buffer);
    for (std::size_t m = 0; m < buffer.size(); ++m) corr[m] += buffer[m];
  }
  MsdCurve c;
  c.kind = MsdKind::kTimeAveraged;
  c.axis = axis;
  for (std::size_t m = 1; m < lags; ++m) {
    if (pairs[m] <= 0.0) continue;
    c.lags.push_back(static_cast<long>(m));
    c.tau.push_back(static_cast<double>(m) * set.frame_dt);
    if (squares) c.msd.push_back((s1[m] - 2.0 * corr[m]) / pairs[m]);
    c.pairs.push_back(pairs[m]);
    c.mean_displacement.push_back(displacement[m] / pairs[m]);
  }
  return c;
}

MsdCurve aging(const TrackSet& set, Axis axis, const MsdOptions& options, bool squares) {
  const long r = options.reference_frame;
  long max_lag = 0;
  for (const Track& t : set.tracks) {
    if (t.first_frame <= r && t.last_frame() > r) max_lag = std::max(max_lag, t.last_frame() - r);
  }
  if (options.max_lag > 0) max_lag = std::min(max_lag, options.max_lag);
  if (max_lag < 1) {
    throw InvalidParameter("compute_msd", "t_ref (frame)", static_cast<double>(r),
                           "no track is present at t_ref and at a later frame");
  }
  const auto lags = static_cast<std::size_t>(max_lag) + 1;
  std::vector<double> sq(lags, 0.0), sum(lags, 0.0), count(lags, 0.0);
  for (const Track& t : set.tracks) {
    if (t.first_frame > r || t.last_frame() <= r) continue;
    const std::vector<double>& x = t.component(axis);
    const auto i0 = static_cast<std::size_t>(r - t.first_frame);
    const long reach = std::min(max_lag, t.last_frame() - r);
    for (long m = 1; m <= reach; ++m) {
      const double d = x[i0 + static_cast<std::size_t>(m)] - x[i0];
      const auto um = static_cast<std::size_t>(m);
      sq[um] += d * d;
      sum[um] += d;
      count[um] += 1.0;
    }
  }
  MsdCurve c;
  c.kind = MsdKind::kAging;
  c.axis = axis;
  c.reference_frame = r;
  for (std::size_t m = 1; m < lags; ++m) {
    if (count[m] <= 0.0) continue;
    c.lags.push_back(static_cast<long>(m));
    c.tau.push_back(static_cast<double>(m) * set.frame_dt);
    if (squares) c.msd.push_back(sq[m] / count[m]);
    c.pairs.push_back(count[m]);
    c.mean_displacement.push_back(sum[m] / count[m]);
  }
  return c;
}

}  // namespace

void validate(const MsdOptions& options) {
  if (options.reference_frame < 0) {
    throw InvalidParameter("MsdOptions", "reference_frame",
                           static_cast<double>(options.reference_frame), "must be >= 0");
  }
  if (options.max_lag < 0) {
    throw InvalidParameter("MsdOptions", "max_lag", static_cast<double>(options.max_lag),
                           "must be >= 0 (0: every lag the data have)");
  }
}

long reference_frame_of(const TrackSet& tracks,
                        double t_ref,
                        const std::string& where,
                        const std::string& name) {
  const double k = (t_ref - tracks.t0) / tracks.frame_dt;
  constexpr double kGridTolerance = 1e-6;  // as for the file's own times
  if (!(std::abs(k - std::round(k)) <= kGridTolerance) || k < 0.0 ||
      k > static_cast<double>(tracks.n_frames - 1)) {
    throw InvalidParameter(where, name, t_ref,
                           "must be a frame time in [" + format_double(tracks.t0) + ", " +
                               format_double(tracks.time_of_frame(tracks.n_frames - 1)) +
                               "] (dt = " + format_double(tracks.frame_dt) + ")");
  }
  return std::lround(k);
}

MsdCurve compute_msd(const TrackSet& tracks, Axis axis, const MsdOptions& options) {
  validate(options);
  return options.kind == MsdKind::kAging ? aging(tracks, axis, options, true)
                                         : time_averaged(tracks, axis, options, true);
}

MsdCurve mean_displacement(const TrackSet& tracks, Axis axis, const MsdOptions& options) {
  validate(options);
  return options.kind == MsdKind::kAging ? aging(tracks, axis, options, false)
                                         : time_averaged(tracks, axis, options, false);
}

std::vector<double> squared_displacement_sums_fft(std::span<const double> x, long max_lag) {
  const long n = static_cast<long>(x.size());
  if (n < 1 || max_lag < 0 || max_lag >= n) {
    throw InvalidParameter("squared_displacement_sums_fft", "max_lag", static_cast<double>(max_lag),
                           "must be in [0, N-1]");
  }
  const std::vector<double> a = centred(x);
  const std::size_t nfft = detail::padded_length(a.size());
  std::vector<double> power(nfft / 2 + 1, 0.0);
  detail::Autocorrelator fft;
  fft.add_power_spectrum(a, nfft, power);
  const auto lags = static_cast<std::size_t>(max_lag) + 1;
  std::vector<double> corr(lags, 0.0), s(lags, 0.0);
  fft.correlation_from_power(power, nfft, corr);
  add_s1(a, max_lag, s);
  for (std::size_t m = 0; m < lags; ++m) s[m] -= 2.0 * corr[m];
  s[0] = 0.0;  // exactly, rather than the rounding residue of S1(0) - 2 A(0)
  return s;
}

double squared_displacement_sums_error_bound(std::span<const double> x) {
  if (x.empty()) return 0.0;
  const auto n = static_cast<double>(x.size());
  double mean = 0.0;
  for (double v : x) mean += v / n;
  double sum_a2 = 0.0;
  for (double v : x) sum_a2 += (v - mean) * (v - mean);
  const double eta = 7.0 * std::numeric_limits<double>::epsilon();  // Higham Thm 24.2
  return 3.0 * std::log2(2.0 * n) * eta * sum_a2;
}

std::vector<double> squared_displacement_sums_direct(std::span<const double> x, long max_lag) {
  const long n = static_cast<long>(x.size());
  if (n < 1 || max_lag < 0 || max_lag >= n) {
    throw InvalidParameter("squared_displacement_sums_direct", "max_lag",
                           static_cast<double>(max_lag), "must be in [0, N-1]");
  }
  std::vector<double> s(static_cast<std::size_t>(max_lag) + 1, 0.0);
  for (long m = 1; m <= max_lag; ++m) {
    double sum = 0.0;
    for (long k = 0; k + m < n; ++k) {
      const double d = x[static_cast<std::size_t>(k + m)] - x[static_cast<std::size_t>(k)];
      sum += d * d;
    }
    s[static_cast<std::size_t>(m)] = sum;
  }
  return s;
}

Eigen::MatrixXd per_track_msd(const TrackSet& tracks,
                              Axis axis,
                              const MsdOptions& options,
                              std::span<const long> lags) {
  validate(options);
  if (lags.empty()) throw std::invalid_argument("per_track_msd: no lags given");
  const long max_lag = *std::max_element(lags.begin(), lags.end());
  if (*std::min_element(lags.begin(), lags.end()) < 1) {
    throw std::invalid_argument("per_track_msd: lags must be >= 1 frame");
  }
  const long r = options.reference_frame;
  auto covers = [&](const Track& t) {
    return options.kind == MsdKind::kAging ? t.first_frame <= r && t.last_frame() >= r + max_lag
                                           : t.size() > max_lag;
  };
  // Counted first, so that the rows go straight into the matrix (no per-row vectors).
  Eigen::Index n_rows = 0;
  for (const Track& t : tracks.tracks) n_rows += covers(t) ? 1 : 0;
  Eigen::MatrixXd m(n_rows, static_cast<Eigen::Index>(lags.size()));
  std::vector<const Track*> rows;  // the covering tracks, in order: row i of m
  rows.reserve(static_cast<std::size_t>(n_rows));
  for (const Track& t : tracks.tracks) {
    if (covers(t)) rows.push_back(&t);
  }
  auto fill = [&](std::size_t i) {
    const Track& t = *rows[i];
    const std::vector<double>& x = t.component(axis);
    for (std::size_t j = 0; j < lags.size(); ++j) {
      double value = 0.0;
      if (options.kind == MsdKind::kAging) {
        const auto i0 = static_cast<std::size_t>(r - t.first_frame);
        const double d = x[i0 + static_cast<std::size_t>(lags[j])] - x[i0];
        value = d * d;
      } else {
        const long n = t.size(), lag = lags[j];
        double sum = 0.0;
        for (long k = 0; k + lag < n; ++k) {
          const double d = x[static_cast<std::size_t>(k + lag)] - x[static_cast<std::size_t>(k)];
          sum += d * d;
        }
        value = sum / static_cast<double>(n - lag);
      }
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = value;
    }
  };
  // The time-averaged rows cost O(N) per lag: blocks of rows on a pool when there is enough
  // work (each row is written by one task: the same digits for every thread count).
  const double work =
      options.kind == MsdKind::kTimeAveraged
          ? static_cast<double>(tracks.sample_count()) * static_cast<double>(lags.size())
          : 0.0;
  constexpr double kParallelWork = 1e6;
  const int threads = core::resolve_thread_count(options.threads);
  if (work > kParallelWork && threads > 1 && rows.size() > 1) {
    detail::WorkerPool pool(threads);
    constexpr std::size_t kRowsPerTask = 16;
    pool.run((rows.size() + kRowsPerTask - 1) / kRowsPerTask, [&](std::size_t b) {
      const std::size_t end = std::min(rows.size(), (b + 1) * kRowsPerTask);
      for (std::size_t i = b * kRowsPerTask; i < end; ++i) fill(i);
    });
  } else {
    for (std::size_t i = 0; i < rows.size(); ++i) fill(i);
  }
  return m;
}

}  // namespace anomdiff::stats
