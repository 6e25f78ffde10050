#include "stats/anomalous_exponent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/errors.hpp"
#include "stats/interval_coverage.hpp"
#include "stats/synthetic_tracks.hpp"

namespace anomdiff::stats {
namespace {

// Coverage of the 95% interval over kSeeds independent data sets
// (stats/interval_coverage.hpp). The number of intervals that contain the truth is
// Binomial(kSeeds, 0.95) when the interval is calibrated; the acceptance band holds it with
// probability 1 - kAlpha, so a calibrated interval fails this test by chance once in 1/kAlpha.
constexpr int kSeeds = 300;
constexpr double kAlpha = 1e-3;

ExponentCoverage coverage(const std::function<TrackSet(std::uint64_t)>& make,
                          MsdKind kind,
                          double truth,
                          const std::vector<long>& lags) {
  const ExponentCoverage c = exponent_interval_coverage({make, kind, kSeeds, 1000}, truth, lags);
  std::printf("coverage of the 95%% interval, %s MSD: sandwich %d/%d, naive %d/%d\n",
              msd_kind_name(kind), c.sandwich.inside, kSeeds, c.naive.inside, kSeeds);
  return c;
}

void expect_calibrated(const CoverageCount& c, const char* what) {
  const BinomialBand band = binomial_acceptance_band(c.trials, c.nominal, kAlpha);
  EXPECT_GE(c.inside, band.low) << what;
  EXPECT_LE(c.inside, band.high) << what;
}

const std::vector<long> kLags = {1, 2, 3, 4, 6, 8, 11, 16};

TEST(FitExponent, IntervalCoversGammaOneForBrownianMotionAtTheNominalRate) {
  for (MsdKind kind : {MsdKind::kAging, MsdKind::kTimeAveraged}) {
    const ExponentCoverage c =
        coverage([](std::uint64_t seed) { return brownian_tracks(60, 33, 0.5, 1.0, seed); }, kind,
                 1.0, kLags);
    expect_calibrated(c.sandwich, msd_kind_name(kind));
  }
}

TEST(FitExponent, IntervalCoversFourThirdsForFractionalBrownianMotion) {
  const ExponentCoverage c =
      coverage([](std::uint64_t seed) { return fbm_tracks(60, 33, 2.0 / 3.0, 1.0, 1.0, seed); },
               MsdKind::kAging, 4.0 / 3.0, kLags);
  expect_calibrated(c.sandwich, "fBm, H = 2/3");
}

TEST(FitExponent, NaiveErrorsThatIgnoreTheLagCorrelationUnderCover) {
  // The aging MSDs of one track at different lags share the same path: treating the lags as
  // independent makes the interval too narrow. Its coverage must fall below the calibrated band.
  const ExponentCoverage c =
      coverage([](std::uint64_t seed) { return brownian_tracks(60, 33, 0.5, 1.0, seed); },
               MsdKind::kAging, 1.0, kLags);
  EXPECT_LT(c.naive.inside, binomial_acceptance_band(kSeeds, 0.95, kAlpha).low);
}

TEST(FitExponent, BallisticMotionHasGammaTwoToRounding) {
  const TrackSet s = ballistic_tracks(40, 50, 1.5, 0.1, 77);
  for (MsdKind kind : {MsdKind::kAging, MsdKind::kTimeAveraged}) {
    MsdOptions m;
    m.kind = kind;
    const ExponentFit f = fit_exponent(s, Axis::kY, m);
    constexpr double kRounding = 1e-9;  // log of MSDs exact to ~1e-12, over a decade of log tau
    EXPECT_NEAR(f.gamma, 2.0, kRounding) << msd_kind_name(kind);
  }
}

TEST(FitExponent, AutomaticLagsAreLogSpacedUpToWhatHalfTheTracksCover) {
  const TrackSet s = brownian_tracks(10, 101, 1.0, 1.0, 1);
  MsdOptions aging;
  aging.kind = MsdKind::kAging;
  const std::vector<long> a = automatic_lags(s, aging, 12);
  EXPECT_EQ(a.front(), 1);
  EXPECT_EQ(a.back(), 100);
  MsdOptions ta;
  const std::vector<long> t = automatic_lags(s, ta, 12);
  EXPECT_EQ(t.back(), 25);  // a quarter of the track
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i], t[i - 1]);
}

TEST(FitExponent, RefusesTooFewTracksOrLags) {
  const TrackSet s = brownian_tracks(5, 40, 1.0, 1.0, 1);
  ExponentOptions o;
  o.lags = {1, 2, 4, 8};
  MsdOptions m;
  m.kind = MsdKind::kAging;
  EXPECT_THROW((void)fit_exponent(s, Axis::kX, m, o), std::invalid_argument);  // 5 < 4 + 2
  o.lags = {3};
  EXPECT_THROW((void)fit_exponent(brownian_tracks(50, 40, 1.0, 1.0, 1), Axis::kX, m, o),
               std::invalid_argument);
}

TEST(LocalSlope, IsTwoThenOneAcrossTheLangevinCrossover) {
  // Exact MSD of a Langevin particle, velocity relaxation time tau_v = 1, D = 1:
  // MSD = 2 D tau_v (tau/tau_v - 1 + exp(-tau/tau_v)) ~ D tau^2/tau_v early, 2 D tau late.
  MsdCurve c;
  for (int i = 0; i <= 600; ++i) {
    const double tau = std::pow(10.0, -3.0 + 6.0 * i / 600.0);
    c.tau.push_back(tau);
    c.msd.push_back(2.0 * (tau + std::expm1(-tau)));
  }
  const LocalSlope s = local_slope(c, 8);
  ASSERT_GT(s.slope.size(), 10u);
  constexpr double kAsymptote = 2e-3;  // the slope is 2 - tau/3 + ... at tau = 1e-3..
  EXPECT_NEAR(s.slope.front(), 2.0, kAsymptote);
  EXPECT_NEAR(s.slope.back(), 1.0, kAsymptote);  // and 1 + 1/tau at tau ~ 1e3
}

TEST(FitTwoRegimes, LocatesTheBallisticToDiffusiveCrossover) {
  std::vector<double> tau, msd;
  for (int i = 0; i <= 140; ++i) {  // tau from 1e-3 to 1e4 tau_v, 20 points per decade
    const double t = std::pow(10.0, -3.0 + 7.0 * i / 140.0);
    tau.push_back(t);
    msd.push_back(2.0 * (t + std::expm1(-t)));
  }
  const CrossoverFit f = fit_two_regimes(tau, msd);
  std::printf("two-regime fit of the exact Langevin MSD: gamma %.4f -> %.4f at tau_c = %.4f\n",
              f.gamma_short, f.gamma_long, f.tau_crossover);
  // The asymptotes D tau^2/tau_v and 2 D tau cross at tau = 2 tau_v; the curve bends over about a
  // decade around it, so the fitted break may sit anywhere within a factor 2 of that.
  EXPECT_GT(f.tau_crossover, 1.0);
  EXPECT_LT(f.tau_crossover, 4.0);
  constexpr double kCurvature = 0.1;  // the bend pulls each fitted slope towards the other
  EXPECT_NEAR(f.gamma_short, 2.0, kCurvature);
  EXPECT_NEAR(f.gamma_long, 1.0, kCurvature);
}

TEST(ExponentOptions, ValidateRefusesABadLevelLagOrCount) {
  ExponentOptions o;
  EXPECT_NO_THROW(validate(o));
  o.level = 1.0;
  EXPECT_THROW(validate(o), InvalidParameter);
  o = ExponentOptions{};
  o.lags = {1, 0};
  EXPECT_THROW(validate(o), InvalidParameter);
  o = ExponentOptions{};
  o.automatic_count = 1;
  EXPECT_THROW(validate(o), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::stats
