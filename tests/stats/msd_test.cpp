#include "stats/msd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/errors.hpp"
#include "core/portable_random.hpp"
#include "stats/drift.hpp"
#include "stats/synthetic_tracks.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::stats {
namespace {

using testing::relative_error;

// The bar for the FFT algorithm against the direct O(N^2) sum, on the lags the
// analyses use (automatic_lags stops at a quarter of a track). At the longest lags S(m) has
// few terms and may be tiny, so there the a priori absolute bound of stats/msd.hpp is asserted
// instead (with seed 1000 the relative error reaches 9e-8 at the longest lags: printed below).
constexpr double kFftVsDirect = 1e-10;

TEST(SquaredDisplacementSums, FftEqualsTheDirectSumOnLongOffsetRandomWalks) {
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 1000}) {
    const TrackSet s = brownian_tracks(1, 4096, 1.0, 1.0, seed);  // offset start in [0, 100)
    const std::vector<double>& x = s.tracks[0].x;
    const long max_lag = 4095;
    const std::vector<double> fft = squared_displacement_sums_fft(x, max_lag);
    const std::vector<double> direct = squared_displacement_sums_direct(x, max_lag);
    const double bound = squared_displacement_sums_error_bound(x);
    double worst_quarter = 0.0, worst_relative = 0.0, worst_in_bounds = 0.0;
    for (long m = 1; m <= max_lag; ++m) {
      const auto k = static_cast<std::size_t>(m);
      const double relative = relative_error(fft[k], direct[k]);
      worst_relative = std::max(worst_relative, relative);  // printed, not asserted (see above)
      if (m <= max_lag / 4) worst_quarter = std::max(worst_quarter, relative);
      worst_in_bounds = std::max(worst_in_bounds, std::abs(fft[k] - direct[k]) / bound);
    }
    EXPECT_LE(worst_quarter, kFftVsDirect) << "seed " << seed;
    EXPECT_LE(worst_in_bounds, 1.0) << "seed " << seed;
    std::printf(
        "FFT vs direct, seed %llu: worst relative error %.3g (lags <= N/4), %.3g (all lags); "
        "worst absolute error %.3g of the a priori bound (all lags)\n",
        static_cast<unsigned long long>(seed), worst_quarter, worst_relative, worst_in_bounds);
  }
}

TEST(SquaredDisplacementSums, FftEqualsTheDirectSumForEveryShortLength) {
  std::mt19937_64 rng(5);
  for (long n = 1; n <= 40; ++n) {
    std::vector<double> x(static_cast<std::size_t>(n));
    for (double& v : x) v = 10.0 + core::standard_normal(rng);
    const auto fft = squared_displacement_sums_fft(x, n - 1);
    const auto direct = squared_displacement_sums_direct(x, n - 1);
    for (long m = 1; m < n; ++m) {
      EXPECT_LE(
          relative_error(fft[static_cast<std::size_t>(m)], direct[static_cast<std::size_t>(m)]),
          kFftVsDirect)
          << "n = " << n << ", m = " << m;
    }
  }
}

TEST(ComputeMsd, TimeAveragedPoolsTracksOfUnequalLengthsLikeTheDirectSum) {
  TrackSet s = brownian_tracks(7, 300, 0.5, 0.1, 3);
  for (std::size_t i = 0; i < s.tracks.size(); ++i) {  // lengths 300, 260, ..., 60
    s.tracks[i].x.resize(300 - 40 * i);
    s.tracks[i].y.resize(300 - 40 * i);
  }
  for (int threads : {1, 3}) {
    MsdOptions o;
    o.kind = MsdKind::kTimeAveraged;
    o.threads = threads;
    const MsdCurve c = compute_msd(s, Axis::kY, o);
    ASSERT_EQ(c.lags.size(), 299u);
    for (std::size_t j = 0; j < c.lags.size(); ++j) {
      const long m = c.lags[j];
      double sum = 0.0, pairs = 0.0;
      for (const Track& t : s.tracks) {
        if (t.size() <= m) continue;
        sum += squared_displacement_sums_direct(t.y, m)[static_cast<std::size_t>(m)];
        pairs += static_cast<double>(t.size() - m);
      }
      EXPECT_LE(relative_error(c.msd[j], sum / pairs), kFftVsDirect) << "lag " << m;
      EXPECT_EQ(c.pairs[j], pairs);
    }
  }
}

TEST(ComputeMsd, IsIndependentOfTheThreadCount) {
  const TrackSet s = brownian_tracks(100, 200, 1.0, 1.0, 8);
  MsdOptions one, many;
  one.threads = 1;
  many.threads = 4;
  EXPECT_EQ(compute_msd(s, Axis::kX, one).msd, compute_msd(s, Axis::kX, many).msd);
}

TEST(MeanDisplacement, IsComputeMsdsMeanDisplacementDigitForDigit) {
  TrackSet s = brownian_tracks(30, 120, 1.0, 0.5, 12);
  for (std::size_t i = 0; i < s.tracks.size(); ++i) {  // unequal lengths and starts
    s.tracks[i].x.resize(120 - 3 * i);
    s.tracks[i].y.resize(120 - 3 * i);
    s.tracks[i].first_frame = static_cast<long>(i % 4);
  }
  for (MsdKind kind : {MsdKind::kAging, MsdKind::kTimeAveraged}) {
    MsdOptions o;
    o.kind = kind;
    o.reference_frame = 2;
    const MsdCurve full = compute_msd(s, Axis::kX, o);
    const MsdCurve mean = mean_displacement(s, Axis::kX, o);
    EXPECT_EQ(mean.lags, full.lags);
    EXPECT_EQ(mean.pairs, full.pairs);
    EXPECT_EQ(mean.mean_displacement, full.mean_displacement);
    EXPECT_TRUE(mean.msd.empty());
  }
}

TEST(PerTrackMsd, IsIndependentOfTheThreadCount) {
  // 200 tracks x 1000 frames x 6 lags: enough work for the time-averaged rows to run in blocks.
  const TrackSet s = brownian_tracks(200, 1000, 1.0, 1.0, 5);
  const std::vector<long> lags = {1, 3, 10, 30, 100, 249};
  MsdOptions one, many;
  one.kind = many.kind = MsdKind::kTimeAveraged;
  one.threads = 1;
  many.threads = 3;
  const Eigen::MatrixXd a = per_track_msd(s, Axis::kY, one, lags);
  const Eigen::MatrixXd b = per_track_msd(s, Axis::kY, many, lags);
  ASSERT_EQ(a.rows(), 200);
  EXPECT_TRUE(a == b);
}

TEST(ComputeMsd, AgingMsdOfBallisticMotionIsExactlyQuadratic) {
  const TrackSet s = ballistic_tracks(50, 40, 2.0, 0.5, 4);
  double v2 = 0.0;
  for (const Track& t : s.tracks) {
    const double v = (t.x[1] - t.x[0]) / 0.5;
    v2 += v * v;
  }
  v2 /= 50.0;
  MsdOptions o;
  o.kind = MsdKind::kAging;
  const MsdCurve c = compute_msd(s, Axis::kX, o);
  ASSERT_EQ(c.lags.size(), 39u);
  constexpr double kRounding = 1e-12;  // x_0 ~ 100 plus v t: a few ulps of 100 relative to v t
  for (std::size_t j = 0; j < c.lags.size(); ++j) {
    EXPECT_LE(relative_error(c.msd[j], v2 * c.tau[j] * c.tau[j]), kRounding);
  }
}

TEST(ComputeMsd, BrownianMsdIsTwoDTauWithinItsStatisticalError) {
  // Aging from t_ref = 0: x(tau) - x(0) ~ N(0, 2 D tau), so the mean of n squares has relative
  // sd sqrt(2/n) = 0.02 for n = 5000; 4.5 sd over 10 lags fails by chance with p < 1e-4.
  constexpr double kD = 0.25;
  const TrackSet s = brownian_tracks(5000, 11, kD, 0.2, 21);
  MsdOptions o;
  o.kind = MsdKind::kAging;
  const MsdCurve c = compute_msd(s, Axis::kY, o);
  const double tolerance = 4.5 * std::sqrt(2.0 / 5000.0);
  for (std::size_t j = 0; j < c.lags.size(); ++j) {
    EXPECT_LE(relative_error(c.msd[j], 2.0 * kD * c.tau[j]), tolerance) << "tau " << c.tau[j];
  }
}

TEST(ComputeMsd, FractionalBrownianMsdIsSigmaSquaredTauToTheTwoH) {
  // Davies-Harte is exact: x(m) - x(0) ~ N(0, sigma^2 m^(2H)). Relative sd of the aging MSD
  // over n = 2000 tracks: sqrt(2/2000) = 0.032; 4.5 sd at each of 5 lags.
  constexpr double kH = 2.0 / 3.0;
  const TrackSet s = fbm_tracks(2000, 65, kH, 1.0, 1.0, 31);
  MsdOptions o;
  o.kind = MsdKind::kAging;
  const MsdCurve c = compute_msd(s, Axis::kX, o);
  const double tolerance = 4.5 * std::sqrt(2.0 / 2000.0);
  for (long m : {1, 4, 16, 32, 64}) {
    const auto j = static_cast<std::size_t>(m - 1);
    EXPECT_LE(relative_error(c.msd[j], std::pow(static_cast<double>(m), 2.0 * kH)), tolerance)
        << "lag " << m;
  }
}

TEST(ComputeMsd, AgingFromALaterReferenceFrameUsesOnlyTracksPresentThere) {
  TrackSet s = ballistic_tracks(3, 10, 1.0, 1.0, 2);
  s.tracks[2].first_frame = 6;  // present from frame 6 on only
  MsdOptions o;
  o.kind = MsdKind::kAging;
  o.reference_frame = 5;
  const MsdCurve c = compute_msd(s, Axis::kX, o);
  EXPECT_EQ(c.lags.size(), 4u);  // frames 6..9
  EXPECT_EQ(c.pairs[0], 2.0);
  o.reference_frame = 20;
  EXPECT_THROW((void)compute_msd(s, Axis::kX, o), std::invalid_argument);
}

TEST(PerTrackMsd, AveragesToTheEnsembleMsdForCompleteTracks) {
  const TrackSet s = brownian_tracks(30, 50, 1.0, 1.0, 9);
  const std::vector<long> lags = {1, 2, 5, 10, 20};
  for (MsdKind kind : {MsdKind::kAging, MsdKind::kTimeAveraged}) {
    MsdOptions o;
    o.kind = kind;
    const Eigen::MatrixXd m = per_track_msd(s, Axis::kX, o, lags);
    ASSERT_EQ(m.rows(), 30);
    const MsdCurve c = compute_msd(s, Axis::kX, o);
    for (std::size_t j = 0; j < lags.size(); ++j) {
      EXPECT_LE(relative_error(m.col(static_cast<Eigen::Index>(j)).mean(),
                               c.msd[static_cast<std::size_t>(lags[j] - 1)]),
                kFftVsDirect);
    }
  }
}

TEST(Drift, GlobalRemovalRecoversTheVelocityWithinItsStatisticalError) {
  TrackSet s = brownian_tracks(400, 101, 1.0, 1.0, 13);
  constexpr double kV = 0.7;
  for (Track& t : s.tracks) {
    for (std::size_t k = 0; k < t.y.size(); ++k) t.y[k] -= kV * static_cast<double>(k);
  }
  const Velocity v = mean_velocity(s);
  // sd of the estimate: sqrt(2 D / (steps dt)) with 40000 steps = 0.0071; 4.5 sd.
  const double tolerance = 4.5 * std::sqrt(2.0 / 40000.0);
  EXPECT_NEAR(v.vy, -kV, tolerance);
  EXPECT_NEAR(v.vx, 0.0, tolerance);
  remove_global_drift(s, v);
  const Velocity after = mean_velocity(s);
  constexpr double kRounding = 1e-12;  // positions ~ 100 minus v t ~ 70
  EXPECT_NEAR(after.vy, 0.0, kRounding);
}

TEST(Drift, LocalFlowRemovalTakesOutASpatiallyVaryingFlow) {
  // Two lanes, x < 0 moving down at 1, x > 0 at 3, no noise: after removal nothing moves.
  TrackSet s;
  s.frame_dt = 1.0;
  s.n_frames = 20;
  for (int i = 0; i < 6; ++i) {
    Track t;
    t.id = i;
    const double x0 = i < 3 ? 1.0 + 0.5 * i : 3.5 + 0.5 * i;  // x in [1, 2] and [5, 6]
    const double speed = i < 3 ? 1.0 : 3.0;
    for (int k = 0; k < 20; ++k) {
      t.x.push_back(x0);
      t.y.push_back(100.0 - speed * k);
    }
    s.tracks.push_back(t);
  }
  // One cell for everything removes only the average flow (2): the lanes still move by +-1.
  TrackSet one_cell = s;
  EXPECT_EQ(remove_local_flow(one_cell, 1000.0), 1);
  MsdOptions first;
  first.kind = MsdKind::kTimeAveraged;
  EXPECT_NEAR(compute_msd(one_cell, Axis::kY, first).msd[0], 1.0, 1e-12);  // (+-1)^2, rounding
  TrackSet lanes = s;
  (void)remove_local_flow(lanes, 4.0);
  MsdOptions o;
  o.kind = MsdKind::kTimeAveraged;
  const MsdCurve c = compute_msd(lanes, Axis::kY, o);
  constexpr double kRounding = 1e-20;  // exact cancellation of equal steps, squared
  for (double m : c.msd) EXPECT_LE(m, kRounding);
}

TEST(MsdOptions, ValidateRefusesNegativeFramesAndLags) {
  MsdOptions o;
  EXPECT_NO_THROW(validate(o));
  o.reference_frame = -1;
  EXPECT_THROW(validate(o), InvalidParameter);
  o = MsdOptions{};
  o.max_lag = -2;
  EXPECT_THROW(validate(o), InvalidParameter);
  const TrackSet s = brownian_tracks(4, 10, 1.0, 1.0, 3);
  EXPECT_THROW((void)compute_msd(s, Axis::kX, o), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::stats
