#include "stats/anomalous_exponent.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "stats/log_lags.hpp"

namespace anomdiff::stats {

namespace {

// The power law mu_j = exp(x_j' beta) through the mean MSDs m_j by the estimating equation
// sum_j (m_j/mu_j - 1) x_j = 0 (a Gamma GLM with log link). It is linear in the means, so,
// unlike least squares on log m_j, it has no Jensen bias E log m < log E m, which is large
// at short lags when the squared displacements are heavy-tailed. Newton from the log fit;
// NaN when it does not converge.
Eigen::Vector2d solve_power_law(std::span<const double> m, std::span<const double> l) {
  // Scalar sums over the lags (no allocation: the bootstrap calls this a thousand times).
  const double n = static_cast<double>(m.size());
  double sl = 0.0, sll = 0.0, sz = 0.0, slz = 0.0;
  for (std::size_t j = 0; j < m.size(); ++j) {
    const double z = std::log(m[j]);
    sl += l[j];
    sll += l[j] * l[j];
    sz += z;
    slz += l[j] * z;
  }
  // The log-scale least-squares start.
  double g = (n * slz - sl * sz) / (n * sll - sl * sl);
  double a = (sz - g * sl) / n;
  for (int it = 0; it < 100; ++it) {
    double u0 = 0.0, u1 = 0.0, j00 = 0.0, j01 = 0.0, j11 = 0.0;
    for (std::size_t j = 0; j < m.size(); ++j) {
      const double ratio = m[j] * std::exp(-(a + g * l[j]));
      u0 += ratio - 1.0;
      u1 += (ratio - 1.0) * l[j];
      j00 += ratio;
      j01 += ratio * l[j];
      j11 += ratio * l[j] * l[j];
    }
    const double det = j00 * j11 - j01 * j01;
    const double da = (j11 * u0 - j01 * u1) / det, dg = (j00 * u1 - j01 * u0) / det;
    if (!std::isfinite(da) || !std::isfinite(dg)) break;
    a += da;
    g += dg;
    // 1e-12 in log MSD and gamma: near the rounding level of the sums above.
    if (std::max(std::abs(da), std::abs(dg)) < 1e-12) return {a, g};
  }
  if (std::isfinite(a) && std::isfinite(g)) return {a, g};  // slow final digits only
  return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

std::vector<long> automatic_lags(const TrackSet& tracks, const MsdOptions& msd, long count) {
  std::vector<long> reach;  // per usable track, the largest lag it covers
  for (const Track& t : tracks.tracks) {
    if (msd.kind == MsdKind::kAging) {
      if (t.first_frame <= msd.reference_frame && t.last_frame() > msd.reference_frame) {
        reach.push_back(t.last_frame() - msd.reference_frame);
      }
    } else {
      reach.push_back((t.size() - 1) / 4);
    }
  }
  if (reach.empty()) return {};
  std::sort(reach.begin(), reach.end(), std::greater<>());
  long max_lag = reach[(reach.size() - 1) / 2];  // covered by at least half
  if (msd.max_lag > 0) max_lag = std::min(max_lag, msd.max_lag);
  return log_spaced_lags(1, max_lag, count);
}

void validate(const ExponentOptions& options) {
  if (!(options.level > 0.0 && options.level < 1.0)) {
    throw InvalidParameter("fit_exponent", "level", options.level, "must be in (0, 1)");
  }
  for (const long lag : options.lags) {
    if (lag < 1) {
      throw InvalidParameter("ExponentOptions", "lags", static_cast<double>(lag),
                             "must be >= 1 frame each");
    }
  }
  if (options.automatic_count < 2) {
    throw InvalidParameter("ExponentOptions", "automatic_count",
                           static_cast<double>(options.automatic_count), "must be >= 2");
  }
}

ExponentFit fit_exponent(const TrackSet& tracks,
                         Axis axis,
                         const MsdOptions& msd,
                         const ExponentOptions& options,
                         Eigen::MatrixXd* rows) {
  validate(options);
  std::vector<long> lags =
      options.lags.empty() ? automatic_lags(tracks, msd, options.automatic_count) : options.lags;
  std::sort(lags.begin(), lags.end());
  lags.erase(std::unique(lags.begin(), lags.end()), lags.end());
  if (lags.size() < 2) {
    throw InvalidParameter("fit_exponent", "number of lags", static_cast<double>(lags.size()),
                           "must be >= 2 (the data cover too few lags)");
  }
  Eigen::MatrixXd local;
  Eigen::MatrixXd& y = rows != nullptr ? *rows : local;
  y = per_track_msd(tracks, axis, msd, lags);
  const Eigen::Index n = y.rows(), L = y.cols();
  if (n < L + 2) {
    throw InvalidParameter("fit_exponent", "tracks covering every lag", static_cast<double>(n),
                           "must be >= number of lags + 2 = " + std::to_string(L + 2));
  }
  const Eigen::VectorXd mean = y.colwise().mean();
  if ((mean.array() <= 0.0).any()) {
    throw InvalidParameter("fit_exponent", "MSD", mean.minCoeff(),
                           "must be > 0 at every fitted lag (particles do not move)");
  }
  Eigen::MatrixXd X(L, 2);
  for (Eigen::Index j = 0; j < L; ++j) {
    X(j, 0) = 1.0;
    X(j, 1) = std::log(static_cast<double>(lags[static_cast<std::size_t>(j)]) * tracks.frame_dt);
  }
  std::vector<double> log_tau(static_cast<std::size_t>(L));
  for (Eigen::Index j = 0; j < L; ++j) log_tau[static_cast<std::size_t>(j)] = X(j, 1);
  const Eigen::Vector2d beta =
      solve_power_law(std::span<const double>(mean.data(), static_cast<std::size_t>(L)), log_tau);
  const Eigen::VectorXd mu = (X * beta).array().exp();
  // Per-track scores psi_i = sum_j (y_ij/mu_j - 1) x_j, independent across tracks; their mean
  // is the estimating equation, J its Jacobian.
  const Eigen::MatrixXd r = (y.array().rowwise() / mu.transpose().array() - 1.0).matrix();
  const Eigen::MatrixXd psi = r * X;  // n x 2
  const Eigen::MatrixXd psi_c = psi.rowwise() - psi.colwise().mean();
  const Eigen::Matrix2d score_cov =
      (psi_c.transpose() * psi_c) / (static_cast<double>(n - 1) * static_cast<double>(n));
  const Eigen::Matrix2d J = X.transpose() * (mean.cwiseQuotient(mu)).asDiagonal() * X;
  const Eigen::Matrix2d J_inv = J.inverse();
  const Eigen::Matrix2d sandwich = J_inv * score_cov * J_inv.transpose();
  // The same with the lags' covariances dropped (each lag's own variance only).
  const Eigen::MatrixXd r_c = r.rowwise() - r.colwise().mean();
  const Eigen::VectorXd lag_var = r_c.colwise().squaredNorm().transpose() /
                                  (static_cast<double>(n - 1) * static_cast<double>(n));
  const Eigen::Matrix2d naive = J_inv * (X.transpose() * lag_var.asDiagonal() * X) * J_inv;
  ExponentFit f;
  f.kind = msd.kind;
  f.axis = axis;
  f.lags = lags;
  f.tau_min = static_cast<double>(lags.front()) * tracks.frame_dt;
  f.tau_max = static_cast<double>(lags.back()) * tracks.frame_dt;
  f.tracks_used = static_cast<long>(n);
  f.gamma = beta(1);
  f.prefactor = std::exp(beta(0));
  f.gamma_err = std::sqrt(std::max(sandwich(1, 1), 0.0));
  f.naive_gamma_err = std::sqrt(std::max(naive(1, 1), 0.0));
  f.level = options.level;
  const boost::math::students_t t_dist(static_cast<double>(n - 1));
  const double t = boost::math::quantile(t_dist, 0.5 + 0.5 * options.level);
  f.ci_low = f.gamma - t * f.gamma_err;
  f.ci_high = f.gamma + t * f.gamma_err;
  return f;
}

double exponent_of_rows(const Eigen::MatrixXd& rows,
                        std::span<const Eigen::Index> pick,
                        std::span<const double> log_tau) {
  const auto L = static_cast<std::size_t>(rows.cols());
  if (pick.size() < 2 || log_tau.size() != L) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> mean(L, 0.0);
  for (std::size_t j = 0; j < L; ++j) {
    const auto col = static_cast<Eigen::Index>(j);
    for (Eigen::Index i : pick) mean[j] += rows(i, col);
    mean[j] /= static_cast<double>(pick.size());
    if (!(mean[j] > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  }
  return solve_power_law(mean, log_tau)(1);
}

LocalSlope local_slope(const MsdCurve& curve, int points_per_decade) {
  LocalSlope s;
  if (curve.tau.size() < 3 || points_per_decade < 1) return s;
  // Indices of log-spaced points (distinct), then centred differences between neighbours.
  std::vector<std::size_t> idx;
  const double l0 = std::log10(curve.tau.front()), l1 = std::log10(curve.tau.back());
  const long points = std::max<long>(3, std::lround((l1 - l0) * points_per_decade) + 1);
  for (long i = 0; i < points; ++i) {
    const double target = l0 + (l1 - l0) * static_cast<double>(i) / static_cast<double>(points - 1);
    const auto it =
        std::lower_bound(curve.tau.begin(), curve.tau.end(), std::pow(10.0, target) * (1 - 1e-12));
    const auto j = static_cast<std::size_t>(
        std::min<long>(it - curve.tau.begin(), static_cast<long>(curve.tau.size()) - 1));
    if (idx.empty() || j > idx.back()) idx.push_back(j);
  }
  for (std::size_t k = 1; k + 1 < idx.size(); ++k) {
    const std::size_t a = idx[k - 1], b = idx[k + 1];
    if (!(curve.msd[a] > 0.0 && curve.msd[b] > 0.0)) continue;
    s.tau.push_back(curve.tau[idx[k]]);
    s.slope.push_back(std::log(curve.msd[b] / curve.msd[a]) /
                      std::log(curve.tau[b] / curve.tau[a]));
  }
  return s;
}

namespace {

// Least squares of broken lines through (l, z) with their break at c, one c after another: the
// design matrix and its decomposition are kept between calls (a fit of ~500 lags is ~3 us of
// arithmetic; allocating them took several times that, 441 times a fit).
class BrokenLine {
 public:
  BrokenLine(std::span<const double> l, std::span<const double> z)
      : l_(l), A_(static_cast<Eigen::Index>(l.size()), 3), qr_(A_.rows(), 3) {
    b_ = Eigen::Map<const Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(z.size()));
    A_.col(0).setOnes();
  }

  // The fit with its break at c: the RSS and the slopes.
  CrossoverFit at(double c) {
    for (std::size_t i = 0; i < l_.size(); ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      A_(r, 1) = std::min(l_[i] - c, 0.0);
      A_(r, 2) = std::max(l_[i] - c, 0.0);
    }
    qr_.compute(A_);
    const Eigen::Vector3d p = qr_.solve(b_);
    CrossoverFit f;
    f.gamma_short = p(1);
    f.gamma_long = p(2);
    f.tau_crossover = std::exp(c);
    f.rss = (A_ * p - b_).squaredNorm();
    return f;
  }

 private:
  std::span<const double> l_;
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
};

}  // namespace

CrossoverFit fit_two_regimes(std::span<const double> tau, std::span<const double> msd) {
  if (tau.size() != msd.size() || tau.size() < 5) {
    throw InvalidParameter("fit_two_regimes", "points", static_cast<double>(tau.size()),
                           "need >= 5 (tau, MSD) pairs of equal length");
  }
  std::vector<double> l, z;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    if (tau[i] > 0.0 && msd[i] > 0.0) {
      l.push_back(std::log(tau[i]));
      z.push_back(std::log(msd[i]));
    }
  }
  if (l.size() < 5) {
    throw InvalidParameter("fit_two_regimes", "positive points", static_cast<double>(l.size()),
                           "need >= 5");
  }
  // The break must leave at least two points on each side.
  const double lo = l[1], hi = l[l.size() - 2];
  BrokenLine broken_line(l, z);
  constexpr int kGrid = 200;
  double best_c = lo;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kGrid; ++i) {
    const double c = lo + (hi - lo) * i / kGrid;
    const double rss = broken_line.at(c).rss;
    if (rss < best) {
      best = rss;
      best_c = c;
    }
  }
  // Golden-section refinement within one grid cell either side.
  const double cell = (hi - lo) / kGrid;
  double a = std::max(lo, best_c - cell), b = std::min(hi, best_c + cell);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 60; ++it) {
    const double c1 = b - g * (b - a), c2 = a + g * (b - a);
    if (broken_line.at(c1).rss < broken_line.at(c2).rss) {
      b = c2;
    } else {
      a = c1;
    }
  }
  return broken_line.at(0.5 * (a + b));
}

}  // namespace anomdiff::stats
