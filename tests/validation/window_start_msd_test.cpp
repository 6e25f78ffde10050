// Displacements that start inside the trajectory window (validation/cases/window_start_msd.hpp):
// on grains drifting through a window with Brownian noise, followed beyond it, the estimator
// recovers 2 D tau where window-only tracks (the old analysis) are biased; the per-lag removal
// of the mean flow recovers 2 D t in an accelerating flow where one velocity per strip does
// not (claim 9); pooling by sums equals one pass; survival counts the grains that left.
#include "validation/cases/window_start_msd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "stats/anomalous_exponent.hpp"
#include "stats/msd.hpp"

namespace anomdiff::validation {
namespace {

constexpr double kDt = 0.05;    // [tau] frame interval
constexpr double kSpeed = 1.0;  // [d/tau] downward drift
constexpr double kD = 0.02;     // [d^2/tau] diffusion coefficient of each component
constexpr long kFrames = 600;   // 30 tau
constexpr int kGrains = 6000;
constexpr double kSpread = 0.1;  // [d/tau] sd of each grain's own vertical speed

// Grains that start uniformly in [0, 10) x [0, 40) and drift down, each at its own speed
// kSpeed + N(0, kSpread^2) (in a granular flow a grain's velocity fluctuation persists: the
// fast ones leave a window first), with independent Brownian steps in x and y; the window is
// [0, 10) x [10, 20): its crossing time is 10 tau. The vertical MSD about the mean flow is
// kSpread^2 tau^2 + 2 kD tau.
stats::TrackSet drifting(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> step(0.0, std::sqrt(2.0 * kD * kDt));
  std::normal_distribution<double> spread(0.0, kSpread);
  stats::TrackSet set;
  set.frame_dt = kDt;
  set.n_frames = kFrames;
  for (int g = 0; g < kGrains; ++g) {
    stats::Track t;
    t.id = g;
    double x = 10.0 * u(rng), y = 40.0 * u(rng);
    const double speed = kSpeed + spread(rng);
    for (long k = 0; k < kFrames; ++k) {
      t.x.push_back(x);
      t.y.push_back(y);
      x += step(rng);
      y += -speed * kDt + step(rng);
    }
    set.tracks.push_back(std::move(t));
  }
  return set;
}

const WindowBox kWindow{0.0, 10.0, 10.0, 20.0};

TEST(WindowStartMsd, FollowedGrainsGiveTheTrueVarianceWhereWindowOnlyTracksAreBiased) {
  const stats::TrackSet raw = drifting(11);
  StartSelection starts;
  starts.window = kWindow;
  starts.last = kFrames;
  starts.stride = 1;
  const std::vector<long> lags = {20, 100, 160};  // 1, 5, 8 tau: up to 0.8 crossing times
  const WindowStartCurve followed =
      window_start_msd(raw, raw, stats::Axis::kY, FlowRemoval::kPerLagStrip, starts, lags);
  starts.window_only = true;
  const WindowStartCurve cut =
      window_start_msd(raw, raw, stats::Axis::kY, FlowRemoval::kPerLagStrip, starts, lags);
  ASSERT_EQ(followed.curve.lags.size(), lags.size());
  ASSERT_EQ(cut.curve.lags.size(), lags.size());
  double se_last = 0.0;
  for (std::size_t i = 0; i < lags.size(); ++i) {
    const double tau = followed.curve.tau[i];
    const double truth = kSpread * kSpread * tau * tau + 2.0 * kD * tau;
    // Every start has its end in the data: nothing leaves a track here.
    EXPECT_EQ(followed.survival[i], 1.0);
    // The MSD is a mean of chi^2_1-like variables (variance 2 truth^2); the grains' own speeds
    // make one grain's windows dependent, so count each grain once (kGrains / 4 of them pass
    // the window within the run): a conservative standard error.
    const double se = truth * std::sqrt(2.0 / (kGrains / 4.0));
    se_last = se;
    EXPECT_NEAR(followed.curve.msd[i], truth, 4.0 * se) << "tau = " << tau;
    EXPECT_NEAR(followed.curve.mean_displacement[i], -kSpeed * tau,
                4.0 * std::sqrt(truth / (kGrains / 4.0)));
  }
  // Window-only tracks at 8 tau keep the grains that started high in the window and were slow:
  // fewer than a third of the pairs, a mean displacement that lags behind the flow, and a
  // variance off by more than the tolerance the followed grains meet (the old analysis'
  // survivor bias).
  EXPECT_LT(cut.survival.back(), 0.35);
  const double tau = followed.curve.tau.back();
  const double truth = kSpread * kSpread * tau * tau + 2.0 * kD * tau;
  EXPECT_GT(std::abs(cut.curve.msd.back() - truth), 4.0 * se_last) << cut.curve.msd.back();
  EXPECT_GT(cut.curve.mean_displacement.back(), followed.curve.mean_displacement.back() + 0.1);
}

TEST(WindowStartMsd, StripVelocityAndWindowMeanReadingsAgreeOnAUniformDrift) {
  const stats::TrackSet raw = drifting(12);
  StartSelection starts;
  starts.window = kWindow;
  starts.last = kFrames;
  const std::vector<long> lags = {40};
  stats::TrackSet strip = raw, mean = raw;
  remove_flow_profile(strip, 2.0, &kWindow);
  remove_window_mean(mean, kWindow);
  const double tau = 40 * kDt;
  const double truth = kSpread * kSpread * tau * tau + 2.0 * kD * tau;
  for (const auto& [set, removal] :
       {std::pair{&strip, FlowRemoval::kStripVelocity}, {&mean, FlowRemoval::kWindowMean}}) {
    const WindowStartCurve c = window_start_msd(raw, *set, stats::Axis::kY, removal, starts, lags);
    const double se = truth * std::sqrt(2.0 / (c.curve.pairs[0] / 40.0));
    EXPECT_NEAR(c.curve.msd[0], truth, 4.0 * se) << flow_removal_name(removal);
    // The mean flow is gone: the remaining mean displacement is the noise's.
    EXPECT_NEAR(c.curve.mean_displacement[0], 0.0,
                4.0 * std::sqrt(truth / (c.curve.pairs[0] / 40.0)));
  }
}

TEST(WindowStartMsd, PoolingBySumsEqualsOnePassAndSurvivalCountsGrainsThatLeft) {
  stats::TrackSet raw = drifting(13);
  // Grains "exit" at y < 5: their tracks end there, as at the outlet.
  for (stats::Track& t : raw.tracks) {
    std::size_t k = 0;
    while (k < t.y.size() && t.y[k] >= 5.0) ++k;
    t.x.resize(std::max<std::size_t>(k, 2));
    t.y.resize(std::max<std::size_t>(k, 2));
  }
  StartSelection starts;
  starts.window = kWindow;
  starts.last = kFrames;
  const std::vector<long> lags = {20, 60, 140};  // 1, 3, 7 tau; exits need 5-15 tau of fall
  const WindowStartCurve one =
      window_start_msd(raw, raw, stats::Axis::kX, FlowRemoval::kPerLagStrip, starts, lags);
  stats::TrackSet first = raw, second = raw;
  first.tracks.resize(raw.tracks.size() / 2);
  second.tracks.erase(second.tracks.begin(), second.tracks.begin() + raw.tracks.size() / 2);
  WindowStartSums sums(stats::Axis::kX, FlowRemoval::kPerLagStrip, lags, starts);
  sums.add(first, first);
  WindowStartSums other(stats::Axis::kX, FlowRemoval::kPerLagStrip, lags, starts);
  other.add(second, second);
  sums.add(other);
  const WindowStartCurve pooled = sums.curve(kDt);
  constexpr double kRounding = 1e-12;  // the same sums added in another order
  for (std::size_t i = 0; i < lags.size(); ++i) {
    EXPECT_EQ(pooled.curve.pairs[i], one.curve.pairs[i]);
    EXPECT_NEAR(pooled.curve.msd[i] / one.curve.msd[i], 1.0, kRounding);
    EXPECT_EQ(pooled.survival[i], one.survival[i]);
  }
  // A start at height h in [10, 20) exits (y < 5) after (h - 5) / v = 5..15 tau: at 1 tau all
  // survive, at 7 tau those below h = 12 (20 % of the window) are gone.
  EXPECT_EQ(one.survival[0], 1.0);
  EXPECT_NEAR(one.survival[2], 0.8, 0.05);
}

// The early regime (claim 9): grains accelerating from rest (2 d cells of ~240 grains), y = y0 - a
// t^2 / 2, plus Brownian noise. One velocity per strip over the span T (the static reading) leaves
// (a t (t - T) / 2)^2 in the MSD; the per-lag removal leaves 2 D t, gamma = 1.
TEST(RemoveMeanDisplacementPerLag, RecoversDiffusionInAnAcceleratingFlow) {
  constexpr double kAccel = 0.5;
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> step(0.0, std::sqrt(2.0 * kD * kDt));
  stats::TrackSet set;
  set.frame_dt = kDt;
  set.n_frames = 80;  // 4 tau
  for (int g = 0; g < kGrains; ++g) {
    stats::Track t;
    t.id = g;
    double x = 10.0 * u(rng), nx = 0, ny = 0;
    const double y0 = 10.0 + 10.0 * u(rng);
    for (long k = 0; k < set.n_frames; ++k) {
      const double time = kDt * static_cast<double>(k);
      t.x.push_back(x + nx);
      t.y.push_back(y0 - 0.5 * kAccel * time * time + ny);
      nx += step(rng);
      ny += step(rng);
    }
    set.tracks.push_back(std::move(t));
  }
  stats::MsdOptions aging;
  aging.kind = stats::MsdKind::kAging;
  aging.reference_frame = 0;
  stats::ExponentOptions options;
  options.lags = {4, 8, 16, 32, 64};
  const stats::TrackSet per_lag = remove_mean_displacement_per_lag(set, 0, 2.0);
  const stats::ExponentFit good = stats::fit_exponent(per_lag, stats::Axis::kY, aging, options);
  EXPECT_NEAR(good.gamma, 1.0, 4.0 * good.gamma_err) << "+- " << good.gamma_err;
  const stats::MsdCurve curve = stats::compute_msd(per_lag, stats::Axis::kY, aging);
  stats::TrackSet static_reading = set;
  remove_flow_profile(static_reading, 2.0);
  const stats::MsdCurve bad = stats::compute_msd(static_reading, stats::Axis::kY, aging);
  // At t = T/2 (frame 40): per lag 2 D t within 4 se (chi^2_1 mean over kGrains); static:
  // 2 D t + (a T^2 / 8)^2 = 0.08 + 1, far above the truth.
  const double t = 40 * kDt, truth = 2.0 * kD * t;
  EXPECT_NEAR(curve.msd[39], truth, 4.0 * truth * std::sqrt(2.0 / kGrains));
  EXPECT_GT(bad.msd[39], 3.0 * truth);
}

}  // namespace
}  // namespace anomdiff::validation
