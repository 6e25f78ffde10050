// Errors of gamma and q, and their covariance, by resampling whole tracks: the errors that the
// link gamma = 2/(3 - q) is judged with (stats/fit_analysis.hpp).
//
// Why tracks. Displacements of one track are correlated: the time-averaged kind pools its
// overlapping windows, and every lag reuses the same path. Tracks are independent of each
// other. Drawing tracks with replacement (the cluster bootstrap) keeps every correlation
// inside a track, so q's error is right for the time-averaged kind, where the observed
// information and an i.i.d. bootstrap of the pooled displacements count each window as an
// independent datum (2.4x too small at lag 16 of 65 frames). Refitting gamma and q on the same
// resamples gives their correlation.
//
// q: the n-out-of-n track bootstrap, each resample's q by Newton's method from the full fit
// (stats/qgaussian_fit.hpp refit_qgaussian_ml) on its displacements normalised by their own
// sd, as the full fit is. The q estimator is regular for q > 0 (finite Fisher information at
// every q < 3), so this bootstrap is consistent even where the displacements have no variance.
// Resamples are capped at about max_q_values displacements (fewer tracks per resample) and
// the variance scaled back by m/n, exact for an estimator with a sqrt(n) rate.
//
// gamma: the per-track squared displacements y have a power-law tail P(y > s) ~ s^-alpha when
// the steps are heavy-tailed. For alpha < 2 (a displacement tail index below 4, e.g. Student-t
// with 3 dof, q = 3/2) Var(y) is infinite: the mean MSD converges at the rate n^-(1-1/alpha),
// not n^-1/2, and both the sandwich and the n-out-of-n bootstrap under-cover (85% for a 95%
// interval at Student-t(3) steps). The m-out-of-n bootstrap stays consistent there when its
// spread is rescaled by the rate (Athreya, Ann. Stat. 15, 724, 1987; Bickel, Goetze & van Zwet,
// Stat. Sinica 7, 1, 1997):
//   d_b = (m/n)^r (gamma*_m,b - gamma_hat),  r = 1 - 1/min(alpha_hat, 2),  m = ceil(n^(2/3)),
// alpha_hat the Hill estimate of y at the shortest fitted lag from its k = max(10, sqrt(n))
// largest values, and the basic interval [gamma_hat - d_(1+level)/2, gamma_hat - d_(1-level)/2].
// With alpha_hat >= 2 (light tails) r = 1/2 and the interval is the ordinary rescaled
// m-out-of-n one. Hill's estimate is biased low for the squares of t-like laws at moderate k,
// which only widens the interval. alpha_hat <= 1 (the MSD may not exist) gives r = 0.
// Coverage at Student-t(3) and t(2.5) steps is tested in tests/stats/track_bootstrap_test.cpp.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "stats/msd.hpp"
#include "stats/trajectory.hpp"

namespace anomdiff::stats {

struct TrackBootstrapOptions {
  int q_resamples = 200;       // n-out-of-n resamples for q's error and the correlation
  int gamma_resamples = 1000;  // m-out-of-n resamples for gamma's interval (cheap)
  std::uint64_t seed = 1;
  double level = 0.95;
  // Displacements per q resample, about (but >= 50 tracks): above, fewer tracks per resample.
  // 2e4 values pin q's bootstrap spread as well as more would, and keep 200 refits at seconds
  // (a time-averaged 1000 x 500 file has 5e5 displacements: 137 s uncapped).
  std::size_t max_q_values = 20000;
  int threads = 0;  // 0: hardware concurrency; results do not depend on it
};

// Throws InvalidParameter for negative resample counts, a level outside (0, 1) or
// max_q_values 0; bootstrap_tracks calls it first.
void validate(const TrackBootstrapOptions& options);

struct TrackBootstrap {
  // gamma (m-out-of-n)
  double gamma_low = 0.0, gamma_high = 0.0;
  double gamma_err = 0.0;    // (high - low)/(2 z_(1+level)/2): the interval as a standard error
  double tail_index = 0.0;   // alpha_hat of the per-track squared displacements (Hill)
  double rate = 0.5;         // r
  long gamma_subsample = 0;  // m
  int gamma_resamples = 0;   // that gave a gamma
  bool gamma_valid = false;  // false: too few tracks, or too few resamples gave a gamma
  // q (n-out-of-n, or m_q-out-of-n above max_q_values)
  double q_err = 0.0;
  long q_subsample = 0;  // tracks per q resample
  int q_resamples = 0;   // that converged
  int q_failed = 0;      // that did not converge or ended at a bound of q
  bool q_valid = false;  // false: no q resamples were asked for, or more than 10% failed
  double gamma_q_correlation = 0.0;  // of (gamma*, q*) over the same n-out-of-n resamples
  std::string message;               // why something is not valid
};

// The data of one axis: `rows` = per_track_msd(tracks, axis, msd, lags) and `displacements`
// = displacements(tracks, axis, msd, lag), both in the order of tracks.tracks; q_start the full
// fit's (q, mu, log s) on the normalised displacements. Throws std::logic_error when the rows
// or displacements do not match the tracks they are said to come from.
struct TrackBootstrapInput {
  const TrackSet* tracks = nullptr;
  Axis axis = Axis::kX;
  MsdOptions msd;
  std::vector<long> lags;
  const Eigen::MatrixXd* rows = nullptr;
  long displacement_lag = 1;
  std::span<const double> displacements;
  double gamma = 0.0;
  Eigen::Vector3d q_start = Eigen::Vector3d(1.0, 0.0, 0.0);
  bool fit_q = true;  // false: gamma only (no q resamples)
};

[[nodiscard]] TrackBootstrap bootstrap_tracks(const TrackBootstrapInput& input,
                                              const TrackBootstrapOptions& options = {});

// Hill's estimate of the tail index from the k largest of `values` (> 0): 1 / mean of
// log(v_(i)/v_(k+1)), i = 1..k. NaN when fewer than k + 1 positive values.
[[nodiscard]] double hill_tail_index(std::span<const double> values, std::size_t k);

}  // namespace anomdiff::stats
