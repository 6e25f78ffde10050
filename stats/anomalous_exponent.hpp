// The anomalous exponent gamma of MSD(tau) ~ A tau^gamma, with an error bar that accounts for
// the correlation between lags.
//
// The per-track MSDs y_ij (track i, lag tau_j; stats/msd.hpp per_track_msd) are independent
// across tracks but strongly correlated across lags (the same path enters every lag). With
// ybar_j their mean over the n tracks that cover the whole lag range, the power law
// mu_j = A tau_j^gamma solves the estimating equation sum_j (ybar_j/mu_j - 1) (1, log tau_j) = 0
// (a Gamma GLM with log link). It is linear in the means, so it has none of the Jensen bias of
// least squares on log ybar_j (E log ybar < log E ybar, worst at short lags when squared
// displacements are heavy-tailed: +0.05 in gamma at Student-t(3) steps, 60 tracks). Its
// covariance is the sandwich J^-1 Cov(psi) J^-1 / n over the per-track scores
// psi_i = sum_j (y_ij/mu_j - 1) (1, log tau_j), which stays valid however the lags are
// correlated (the naive error, which keeps each lag's own variance only, is reported too, to
// show how far off that is). The interval is gamma +- t_{n-1}((1+level)/2) se. Coverage is
// checked on Brownian motion, ballistic motion and fractional Brownian motion in
// tests/stats/anomalous_exponent_test.cpp; with heavy tails the sandwich under-covers and
// `fit` uses the track bootstrap (stats/track_bootstrap.hpp).
// Valid when the tracks are independent of each other; tracks that move together (a
// granular flow's collective rearrangements) make every across-track error too small.
#pragma once

#include <span>
#include <vector>

#include "stats/msd.hpp"
#include "stats/trajectory.hpp"

namespace anomdiff::stats {

struct ExponentOptions {
  std::vector<long> lags;  // in frames; empty: automatic_lags(...)
  double level = 0.95;     // confidence level of the interval
  long automatic_count = 12;
};

// Throws InvalidParameter for a level outside (0, 1), a lag below 1 frame or an
// automatic_count below 2 (a line needs two points); fit_exponent calls it first.
void validate(const ExponentOptions& options);

struct ExponentFit {
  MsdKind kind = MsdKind::kTimeAveraged;
  Axis axis = Axis::kX;
  std::vector<long> lags;
  double tau_min = 0.0, tau_max = 0.0;
  long tracks_used = 0;
  double gamma = 0.0;
  double gamma_err = 0.0;  // sandwich standard error
  double ci_low = 0.0, ci_high = 0.0;
  double level = 0.95;
  double prefactor = 0.0;        // A
  double naive_gamma_err = 0.0;  // assuming independent lags: too small, for comparison
};

// Log-spaced distinct lags from 1 to the largest lag that at least half of the usable tracks
// cover (aging: tracks present at t_ref; time-averaged: tracks longer than the lag, capped at a
// quarter of that length so that each lag has many independent displacements).
[[nodiscard]] std::vector<long> automatic_lags(const TrackSet& tracks,
                                               const MsdOptions& msd,
                                               long count);

// Throws InvalidParameter for fewer than 2 lags, a level outside (0, 1), or fewer than
// lags + 2 tracks covering the range (the covariance would be singular). `rows`, if given,
// receives the per_track_msd matrix the fit used (at ExponentFit::lags), for callers that
// resample it (stats/track_bootstrap.hpp) without computing it again.
[[nodiscard]] ExponentFit fit_exponent(const TrackSet& tracks,
                                       Axis axis,
                                       const MsdOptions& msd,
                                       const ExponentOptions& options = {},
                                       Eigen::MatrixXd* rows = nullptr);

// gamma alone, by fit_exponent's weighted log fit, from the rows `pick` (repeats allowed) of a
// per_track_msd matrix at lags whose logs (log tau) are `log_tau`: the estimator the resamples
// of stats/track_bootstrap.hpp recompute. NaN when a lag's mean MSD is not positive or fewer
// than two rows are picked.
[[nodiscard]] double exponent_of_rows(const Eigen::MatrixXd& rows,
                                      std::span<const Eigen::Index> pick,
                                      std::span<const double> log_tau);

// d log MSD / d log tau by centred differences over log-spaced points of the curve (about
// points_per_decade per decade, so that noise at long lags is not amplified).
struct LocalSlope {
  std::vector<double> tau, slope;
};
[[nodiscard]] LocalSlope local_slope(const MsdCurve& curve, int points_per_decade = 8);

// A continuous broken power law in log-log: log MSD = a + g1 (l - c) for l < c and
// a + g2 (l - c) for l >= c (l = log tau), least squares over the given points, the break c
// found by a grid over the interior then golden-section refinement. tau_c = e^c is the
// crossover, e.g. ballistic (g1 = 2) to diffusive (g2 = 1).
struct CrossoverFit {
  double gamma_short = 0.0, gamma_long = 0.0, tau_crossover = 0.0, rss = 0.0;
};
[[nodiscard]] CrossoverFit fit_two_regimes(std::span<const double> tau,
                                           std::span<const double> msd);

}  // namespace anomdiff::stats
