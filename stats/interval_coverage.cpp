#include "stats/interval_coverage.hpp"

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "nlde/qgaussian.hpp"
#include "nlde/qgaussian_sampling.hpp"
#include "stats/anomalous_exponent.hpp"
#include "stats/displacement_pdf.hpp"
#include "stats/qgaussian_fit.hpp"
#include "stats/track_bootstrap.hpp"

namespace anomdiff::stats {

BinomialBand binomial_acceptance_band(int trials, double nominal, double alpha) {
  constexpr const char* kWhere = "binomial_acceptance_band";
  if (trials < 1) throw InvalidParameter(kWhere, "trials", trials, "must be >= 1");
  if (!(nominal > 0.0 && nominal < 1.0))
    throw InvalidParameter(kWhere, "nominal", nominal, "must lie in (0, 1)");
  if (!(alpha > 0.0 && alpha < 1.0))
    throw InvalidParameter(kWhere, "alpha", alpha, "must lie in (0, 1)");
  // The tightest equal-tail band: low is the smallest k with P(X <= k) > alpha/2 (so that
  // P(X < low) <= alpha/2), high the largest k with P(X >= k) > alpha/2. Boost's outward-
  // rounded quantiles give a start at most one step away.
  using boost::math::policies::discrete_quantile;
  using boost::math::policies::integer_round_outwards;
  using Policy = boost::math::policies::policy<discrete_quantile<integer_round_outwards>>;
  const boost::math::binomial_distribution<double, Policy> b(trials, nominal);
  const double tail = alpha / 2;
  BinomialBand band;
  band.low = static_cast<int>(boost::math::quantile(b, tail));
  while (band.low < trials && boost::math::cdf(b, band.low) <= tail) ++band.low;
  band.high = static_cast<int>(boost::math::quantile(boost::math::complement(b, tail)));
  while (band.high > 0 && boost::math::cdf(boost::math::complement(b, band.high - 1)) <= tail)
    --band.high;
  return band;
}

namespace {

// Calls trial(seed, tracks, msd_options) for each data set of the study, in seed order.
template <class Trial>
void for_each_trial(const TrackStudy& study, Trial trial) {
  MsdOptions m;
  m.kind = study.kind;
  m.threads = 1;  // the trials are small; threads would only add overhead
  for (int k = 0; k < study.trials; ++k) {
    const std::uint64_t seed = study.first_seed + static_cast<std::uint64_t>(k);
    trial(seed, study.make(seed), m);
  }
}

}  // namespace

ExponentCoverage exponent_interval_coverage(const TrackStudy& study,
                                            double truth,
                                            std::span<const long> lags) {
  ExponentCoverage c;
  c.sandwich.trials = c.naive.trials = study.trials;
  for_each_trial(study, [&](std::uint64_t, const TrackSet& s, const MsdOptions& m) {
    ExponentOptions o;
    o.lags.assign(lags.begin(), lags.end());
    const ExponentFit f = fit_exponent(s, Axis::kX, m, o);
    c.sandwich.nominal = c.naive.nominal = f.level;
    if (f.ci_low <= truth && truth <= f.ci_high) ++c.sandwich.inside;
    const double t = (f.ci_high - f.gamma) / f.gamma_err;  // the interval's own t quantile
    if (std::abs(f.gamma - truth) <= t * f.naive_gamma_err) ++c.naive.inside;
  });
  return c;
}

BootstrapExponentCoverage bootstrap_exponent_coverage(const TrackStudy& study,
                                                      double truth,
                                                      std::span<const long> lags,
                                                      int resamples) {
  BootstrapExponentCoverage c;
  c.bootstrap.trials = c.sandwich.trials = study.trials;
  const int trials = study.trials;
  for_each_trial(study, [&](std::uint64_t seed, const TrackSet& s, const MsdOptions& m) {
    ExponentOptions o;
    o.lags.assign(lags.begin(), lags.end());
    Eigen::MatrixXd rows;
    const ExponentFit f = fit_exponent(s, Axis::kX, m, o, &rows);
    c.bootstrap.nominal = c.sandwich.nominal = f.level;
    c.mean_error += (f.gamma - truth) / trials;
    if (f.ci_low <= truth && truth <= f.ci_high) ++c.sandwich.inside;
    const std::vector<double> d = displacements(s, Axis::kX, m, f.lags.front());
    TrackBootstrapInput in;
    in.tracks = &s;
    in.msd = m;
    in.lags = f.lags;
    in.rows = &rows;
    in.displacement_lag = f.lags.front();
    in.displacements = d;
    in.gamma = f.gamma;
    in.fit_q = false;
    TrackBootstrapOptions bo;
    bo.gamma_resamples = resamples;
    bo.seed = seed;
    bo.threads = 1;
    const TrackBootstrap b = bootstrap_tracks(in, bo);
    if (b.gamma_valid && b.gamma_low <= truth && truth <= b.gamma_high) ++c.bootstrap.inside;
  });
  return c;
}

TrackQCoverage track_q_coverage(
    const TrackStudy& study, long lag, double q, int resamples, double k_sigma) {
  const int trials = study.trials;
  TrackQCoverage c;
  c.bootstrap.trials = c.observed.trials = trials;
  c.bootstrap.nominal = c.observed.nominal =
      2.0 * boost::math::cdf(boost::math::normal(), k_sigma) - 1.0;
  std::vector<double> estimates;
  for_each_trial(study, [&](std::uint64_t seed, const TrackSet& s, const MsdOptions& m) {
    const std::vector<double> d = displacements(s, Axis::kX, m, lag);
    QFitOptions qo;
    qo.goodness_of_fit = false;
    qo.threads = 1;
    const QGaussianFit f = fit_qgaussian_ml(normalise_by_sd(d), qo);
    estimates.push_back(f.q);
    if (std::abs(f.q - q) <= k_sigma * f.q_err) ++c.observed.inside;
    const std::vector<long> lags{lag, lag + 1};  // rows are needed; gamma is not used here
    const Eigen::MatrixXd rows = per_track_msd(s, Axis::kX, m, lags);
    TrackBootstrapInput in;
    in.tracks = &s;
    in.msd = m;
    in.lags = lags;
    in.rows = &rows;
    in.displacement_lag = lag;
    in.displacements = d;
    in.q_start = Eigen::Vector3d(f.q, f.location, std::log(f.scale));
    TrackBootstrapOptions bo;
    bo.q_resamples = resamples;
    bo.gamma_resamples = 0;
    bo.seed = seed;
    bo.threads = 1;
    const TrackBootstrap b = bootstrap_tracks(in, bo);
    if (b.q_valid && std::abs(f.q - q) <= k_sigma * b.q_err) ++c.bootstrap.inside;
    c.mean_observed_err += f.q_err / trials;
    c.mean_bootstrap_err += b.q_err / trials;
  });
  double mean = 0.0;
  for (double v : estimates) mean += v / trials;
  for (double v : estimates) c.q_sd += (v - mean) * (v - mean);
  c.q_sd = std::sqrt(c.q_sd / (trials - 1));
  return c;
}

CoverageCount q_error_coverage(
    double q, std::size_t n, int trials, double k_sigma, std::uint64_t first_seed) {
  CoverageCount c;
  c.trials = trials;
  const boost::math::normal standard;
  c.nominal = 2.0 * boost::math::cdf(standard, k_sigma) - 1.0;
  const nlde::QGaussian law(q, 0.0, 1.0);
  for (int k = 0; k < trials; ++k) {
    std::mt19937_64 rng(first_seed + static_cast<std::uint64_t>(k));
    const std::vector<double> x = nlde::sample(law, rng, n);
    QFitOptions o;
    o.goodness_of_fit = false;  // only q and its error are needed
    o.threads = 1;
    const QGaussianFit f = fit_qgaussian_ml(x, o);
    if (std::abs(f.q - q) <= k_sigma * f.q_err) ++c.inside;
  }
  return c;
}

}  // namespace anomdiff::stats
