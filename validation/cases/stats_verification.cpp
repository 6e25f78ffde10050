#include "validation/cases/stats_verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "stats/interval_coverage.hpp"
#include "stats/msd.hpp"
#include "stats/synthetic_tracks.hpp"

namespace anomdiff::validation {

namespace {

const std::string kSection = "stats estimators";

// A calibrated interval puts its count inside the Binomial(trials, nominal) band with
// probability 1 - kAlpha: the check fails by chance once in 1/kAlpha reports.
constexpr double kAlpha = 1e-3;

Check coverage_check(std::string name, std::string reference, const stats::CoverageCount& c) {
  const stats::BinomialBand band = stats::binomial_acceptance_band(c.trials, c.nominal, kAlpha);
  Check check;
  check.section = kSection;
  check.name = std::move(name);
  check.reference = std::move(reference);
  check.measured = c.fraction();
  check.tolerance = static_cast<double>(band.low) / c.trials;
  char basis[200];
  std::snprintf(basis, sizeof basis,
                "coverage %d/%d must lie in the Binomial(%d, %.4g) band [%d, %d] (two-sided "
                "alpha = %g); tolerance column: its lower end as a fraction",
                c.inside, c.trials, c.trials, c.nominal, band.low, band.high, kAlpha);
  check.basis = basis;
  check.digits = 0.0;  // a coverage, not a relative error
  check.verdict = c.inside >= band.low && c.inside <= band.high ? Verdict::kHolds : Verdict::kFails;
  return check;
}

// The FFT route's rounding error has an a priori absolute bound, the same for every lag
// (stats/msd.hpp): at the longest lags S(m) has few terms and can be tiny, so a relative error
// there says little. The check measures the worst error over every lag in units of the bound.
std::vector<Check> fft_msd_checks(std::uint64_t seed) {
  const stats::TrackSet s = stats::brownian_tracks(1, 4096, 1.0, 1.0, seed);
  const std::vector<double>& x = s.tracks[0].x;
  const long max_lag = static_cast<long>(x.size()) - 1;
  const std::vector<double> fft = stats::squared_displacement_sums_fft(x, max_lag);
  const std::vector<double> direct = stats::squared_displacement_sums_direct(x, max_lag);
  const double bound = stats::squared_displacement_sums_error_bound(x);
  double worst = 0.0, worst_quarter = 0.0;
  for (long m = 1; m <= max_lag; ++m) {
    const auto k = static_cast<std::size_t>(m);
    worst = std::max(worst, std::abs(fft[k] - direct[k]) / bound);
    if (m <= max_lag / 4)
      worst_quarter = std::max(worst_quarter, std::abs(fft[k] - direct[k]) / direct[k]);
  }
  Check c;
  c.section = kSection;
  c.name = "FFT MSD sums, 4096-frame random walk, every lag: max |S_fft - S_direct| / bound";
  c.reference = "direct O(N^2) sum";
  c.measured = worst;
  c.tolerance = 1.0;
  c.basis = "a priori FFT rounding bound 3 log2(2N) 7 eps sum (x - mean)^2 (Higham, Thm 24.2)";
  c.digits = 0.0;  // in units of the bound, not a relative error
  c.verdict = worst <= c.tolerance ? Verdict::kHolds : Verdict::kFails;
  return {
      c, relative_error_check(kSection, "FFT MSD sums, same walk, lags <= N/4 (those the fits use)",
                              "direct O(N^2) sum", worst_quarter, 1e-10,
                              "the stats issue's bar for the FFT route")};
}

}  // namespace

std::vector<Check> stats_verification(std::uint64_t seed) {
  std::vector<Check> checks;
  checks = fft_msd_checks(seed);

  // The exponent's 95% interval, 300 data sets of 60 tracks x 33 frames at lags 1..16.
  const std::vector<long> lags = {1, 2, 3, 4, 6, 8, 11, 16};
  constexpr int kTrials = 300;
  for (stats::MsdKind kind : {stats::MsdKind::kAging, stats::MsdKind::kTimeAveraged}) {
    const stats::ExponentCoverage c = stats::exponent_interval_coverage(
        {[](std::uint64_t s) { return stats::brownian_tracks(60, 33, 0.5, 1.0, s); }, kind, kTrials,
         seed},
        1.0, lags);
    checks.push_back(coverage_check(
        std::string("95% interval of gamma, Brownian, ") + stats::msd_kind_name(kind) + " MSD",
        "gamma = 1 exactly", c.sandwich));
  }
  const stats::ExponentCoverage fbm = stats::exponent_interval_coverage(
      {[](std::uint64_t s) { return stats::fbm_tracks(60, 33, 2.0 / 3.0, 1.0, 1.0, s); },
       stats::MsdKind::kAging, kTrials, seed},
      4.0 / 3.0, lags);
  checks.push_back(coverage_check("95% interval of gamma, fractional Brownian H = 2/3, aging MSD",
                                  "gamma = 2H = 4/3 exactly", fbm.sandwich));

  // The q fit's observed-information error, 200 samples of 2000 values per q.
  for (double q : {0.5, 1.0, 1.5, 2.0}) {
    const stats::CoverageCount c = stats::q_error_coverage(q, 2000, 200, 2.0, seed);
    char name[96];
    std::snprintf(name, sizeof name, "q within +-2 SE of the ML fit, q = %g, n = 2000", q);
    checks.push_back(coverage_check(name, "exact q-Gaussian samples", c));
  }

  // The errors `fit` uses (stats/track_bootstrap.hpp) where the paper lives: heavy tails and
  // overlapping windows. 200 data sets of 300 Student-t walks x 33 frames; Student-t(2.5) is a
  // known shortfall (docs/stats.md: the estimator's bias there is not removed).
  const std::vector<long> all_lags = {1, 2, 3, 4, 5, 7, 9, 12, 15, 19, 25, 32};
  for (double dof : {3.0, 2.5}) {
    const stats::BootstrapExponentCoverage c = stats::bootstrap_exponent_coverage(
        {[dof](std::uint64_t s) { return stats::student_t_walk_tracks(300, 33, dof, 1.0, s); },
         stats::MsdKind::kAging, 200, seed},
        1.0, all_lags);
    char name[120];
    std::snprintf(name, sizeof name,
                  "95%% interval of gamma (track bootstrap, m-out-of-n), Student-t(%g) steps", dof);
    checks.push_back(coverage_check(name, "gamma = 1 exactly", c.bootstrap));
  }
  const stats::TrackQCoverage ta = stats::track_q_coverage(
      {[](std::uint64_t s) { return stats::brownian_tracks(60, 33, 1.0, 1.0, s); },
       stats::MsdKind::kTimeAveraged, 60, seed},
      8, 1.0, 50, 2.0);
  checks.push_back(coverage_check(
      "q within +-2 SE (track bootstrap), time-averaged displacements at lag 8 of 33 frames",
      "Brownian: q = 1 exactly", ta.bootstrap));
  return checks;
}

}  // namespace anomdiff::validation
