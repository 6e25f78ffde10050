// Coverage experiments: how often a confidence interval or a standard error of the stats
// estimators contains the truth over many independent synthetic data sets, and the binomial
// band that decides whether that count is consistent with the nominal level. One place for
// the computation, so that the unit tests (tests/stats) and the V&V report
// (validation/cases/stats_verification.cpp) run the same experiment.
//
// If an interval is calibrated, the number of data sets whose interval contains the truth is
// Binomial(trials, nominal); the acceptance band [low, high] holds that count with probability
// at least 1 - alpha (equal tails, from Boost.Math's binomial quantiles).
#pragma once

#include <cstdint>
#include <functional>
#include <span>

#include "stats/msd.hpp"
#include "stats/trajectory.hpp"

namespace anomdiff::stats {

struct BinomialBand {
  int low = 0, high = 0;
};
// Throws InvalidParameter for trials < 1, nominal or alpha outside (0, 1).
[[nodiscard]] BinomialBand binomial_acceptance_band(int trials, double nominal, double alpha);

struct CoverageCount {
  int trials = 0;
  int inside = 0;        // intervals (or +-k SE ranges) that contain the truth
  double nominal = 0.0;  // their nominal coverage
  [[nodiscard]] double fraction() const noexcept {
    return trials > 0 ? static_cast<double>(inside) / trials : 0.0;
  }
};

// A replicate study on synthetic tracks: `trials` data sets make(first_seed + k), each analysed
// with the MSD of `kind` on the x component (one thread per set: the sets are small).
struct TrackStudy {
  std::function<TrackSet(std::uint64_t)> make;
  MsdKind kind = MsdKind::kTimeAveraged;
  int trials = 0;
  std::uint64_t first_seed = 0;
};

// The 95% interval of the MSD exponent (stats/anomalous_exponent.hpp) over the study's data
// sets, fitted at `lags`. `sandwich` is the interval the
// library reports; `naive` the same t quantile times the error that assumes independent lags.
struct ExponentCoverage {
  CoverageCount sandwich, naive;
};
[[nodiscard]] ExponentCoverage exponent_interval_coverage(const TrackStudy& study,
                                                          double truth,
                                                          std::span<const long> lags);

// gamma's track-bootstrap interval (stats/track_bootstrap.hpp, gamma part only) against the
// sandwich over the study's data sets, at `lags`; mean_error = mean of
// gamma_hat - truth (the estimator's bias, to compare with the intervals' widths).
struct BootstrapExponentCoverage {
  CoverageCount bootstrap, sandwich;
  double mean_error = 0.0;
};
[[nodiscard]] BootstrapExponentCoverage bootstrap_exponent_coverage(const TrackStudy& study,
                                                                    double truth,
                                                                    std::span<const long> lags,
                                                                    int resamples = 1000);

// q of the displacements at `lag` (normalised by their sd as `fit` does) on the study's data
// sets: how often |q_hat - q| <= k_sigma SE with the observed information and with the
// track bootstrap's error (`resamples` resamples). Nominal: 2 Phi(k_sigma) - 1.
struct TrackQCoverage {
  CoverageCount bootstrap, observed;
  double q_sd = 0.0;  // the true spread of q_hat over the trials
  double mean_observed_err = 0.0, mean_bootstrap_err = 0.0;
};
[[nodiscard]] TrackQCoverage track_q_coverage(
    const TrackStudy& study, long lag, double q, int resamples, double k_sigma);

// The maximum-likelihood q (stats/qgaussian_fit.hpp) over `trials` samples of `n` values of
// the q-Gaussian (q, 0, 1): how often |q_hat - q| <= k_sigma * SE (observed information).
// Nominal: 2 Phi(k_sigma) - 1.
[[nodiscard]] CoverageCount q_error_coverage(
    double q, std::size_t n, int trials, double k_sigma, std::uint64_t first_seed);

}  // namespace anomdiff::stats
