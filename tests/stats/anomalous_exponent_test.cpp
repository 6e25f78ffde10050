#include "stats/anomalous_exponent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "stats/synthetic_tracks.hpp"

namespace anomdiff::stats {
namespace {

// Coverage of the 95% interval over kSeeds independent data sets. The number of intervals
// that contain the truth is Binomial(kSeeds, 0.95) when the interval is calibrated: for
// kSeeds = 300, mean 285, sd 3.77; the band [272, 298] is mean +- 3.5 sd and fails by chance
// with p < 5e-4.
constexpr int kSeeds = 300;
constexpr int kCoverageLow = 272;
constexpr int kCoverageHigh = 298;

struct Coverage {
  int sandwich = 0;
  int naive = 0;
};

Coverage coverage(const std::function<TrackSet(std::uint64_t)>& make,
                  MsdKind kind,
                  double truth,
                  const std::vector<long>& lags) {
  Coverage c;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const TrackSet s = make(1000 + static_cast<std::uint64_t>(seed));
    MsdOptions m;
    m.kind = kind;
    ExponentOptions o;
    o.lags = lags;
    const ExponentFit f = fit_exponent(s, Axis::kX, m, o);
    if (f.ci_low <= truth && truth <= f.ci_high) ++c.sandwich;
    const double t = (f.ci_high - f.gamma) / f.gamma_err;  // the same t quantile
    if (std::abs(f.gamma - truth) <= t * f.naive_gamma_err) ++c.naive;
  }
  std::printf("coverage of the 95%% interval, %s MSD: sandwich %d/%d, naive %d/%d\n",
              msd_kind_name(kind), c.sandwich, kSeeds, c.naive, kSeeds);
  return c;
}

const std::vector<long> kLags = {1, 2, 3, 4, 6, 8, 11, 16};

TEST(FitExponent, IntervalCoversGammaOneForBrownianMotionAtTheNominalRate) {
  for (MsdKind kind : {MsdKind::kAging, MsdKind::kTimeAveraged}) {
    const Coverage c =
        coverage([](std::uint64_t seed) { return brownian_tracks(60, 33, 0.5, 1.0, seed); }, kind,
                 1.0, kLags);
    EXPECT_GE(c.sandwich, kCoverageLow) << msd_kind_name(kind);
    EXPECT_LE(c.sandwich, kCoverageHigh) << msd_kind_name(kind);
  }
}

TEST(FitExponent, IntervalCoversFourThirdsForFractionalBrownianMotion) {
  const Coverage c =
      coverage([](std::uint64_t seed) { return fbm_tracks(60, 33, 2.0 / 3.0, 1.0, 1.0, seed); },
               MsdKind::kAging, 4.0 / 3.0, kLags);
  EXPECT_GE(c.sandwich, kCoverageLow);
  EXPECT_LE(c.sandwich, kCoverageHigh);
}

TEST(FitExponent, NaiveErrorsThatIgnoreTheLagCorrelationUnderCover) {
  // The aging MSDs of one track at different lags share the same path: treating the lags as
  // independent makes the interval too narrow. Its coverage must fall below the calibrated band.
  const Coverage c =
      coverage([](std::uint64_t seed) { return brownian_tracks(60, 33, 0.5, 1.0, seed); },
               MsdKind::kAging, 1.0, kLags);
  EXPECT_LT(c.naive, kCoverageLow);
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

}  // namespace
}  // namespace anomdiff::stats
