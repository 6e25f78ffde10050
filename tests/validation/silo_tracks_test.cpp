#include "validation/cases/silo_tracks.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "validation/cases/silo_evidence.hpp"

namespace anomdiff::validation {
namespace {

constexpr double kRounding = 1e-12;  // sums of a few hundred O(1) numbers

// Two tracks: id 1 on frames 0..9 with y = -k, id 2 on frames 5..14 with y = -2k.
stats::TrackSet two_tracks() {
  stats::TrackSet set;
  set.frame_dt = 0.5;
  set.n_frames = 15;
  stats::Track a;
  a.id = 1;
  stats::Track b;
  b.id = 2;
  b.first_frame = 5;
  for (int k = 0; k < 10; ++k) {
    a.x.push_back(0.0);
    a.y.push_back(-static_cast<double>(k));
    b.x.push_back(1.0);
    b.y.push_back(-2.0 * (k + 5));
  }
  set.tracks = {a, b};
  return set;
}

TEST(FrameRange, CutsAndRebases) {
  const stats::TrackSet cut = frame_range(two_tracks(), 8, 12);
  ASSERT_EQ(cut.tracks.size(), 2u);
  EXPECT_EQ(cut.n_frames, 5);
  EXPECT_NEAR(cut.t0, 4.0, kRounding);
  EXPECT_EQ(cut.tracks[0].first_frame, 0);
  EXPECT_EQ(cut.tracks[0].size(), 2);  // frames 8, 9
  EXPECT_EQ(cut.tracks[1].size(), 5);  // frames 8..12
  EXPECT_NEAR(cut.tracks[1].y[0], -16.0, kRounding);
  EXPECT_EQ(frame_range(two_tracks(), 9, 9).tracks.size(), 0u);  // single frames dropped
}

TEST(EveryNthFrame, KeepsGridFramesOnly) {
  const stats::TrackSet s = every_nth_frame(two_tracks(), 3);
  EXPECT_NEAR(s.frame_dt, 1.5, kRounding);
  ASSERT_EQ(s.tracks.size(), 2u);
  EXPECT_EQ(s.tracks[0].size(), 4);       // frames 0, 3, 6, 9
  EXPECT_EQ(s.tracks[1].first_frame, 2);  // frame 6 = grid frame 2
  EXPECT_NEAR(s.tracks[1].y[0], -12.0, kRounding);
  EXPECT_THROW((void)every_nth_frame(two_tracks(), 0), std::invalid_argument);
}

TEST(PoolRuns, MakesIdsDistinct) {
  const std::vector<stats::TrackSet> runs = {two_tracks(), two_tracks()};
  const stats::TrackSet pooled = pool_runs(runs);
  ASSERT_EQ(pooled.tracks.size(), 4u);
  EXPECT_NE(pooled.tracks[0].id, pooled.tracks[2].id);
  stats::TrackSet other = two_tracks();
  other.frame_dt = 1.0;
  const std::vector<stats::TrackSet> mixed = {two_tracks(), other};
  EXPECT_THROW((void)pool_runs(mixed), std::invalid_argument);
}

TEST(RemoveFlowProfile, TakesOutAnXDependentFlowExactly) {
  // Grains at fixed x in strips of 2 d moving down at v(x) = 1 + 0.1 x: after the removal each
  // track stays at its start (rounding only).
  stats::TrackSet set;
  set.frame_dt = 0.1;
  set.n_frames = 20;
  for (int i = 0; i < 10; ++i) {
    stats::Track t;
    t.id = i;
    const double x = -9.0 + 2.0 * i;
    for (int k = 0; k < 20; ++k) {
      t.x.push_back(x);
      t.y.push_back(30.0 - (1.0 + 0.1 * x) * 0.1 * k);
    }
    set.tracks.push_back(t);
  }
  EXPECT_EQ(remove_flow_profile(set, 2.0), 10);
  for (const stats::Track& t : set.tracks) {
    EXPECT_NEAR(t.y.back(), 30.0, kRounding);
    EXPECT_NEAR(t.x.back(), t.x.front(), kRounding);
  }
  EXPECT_THROW((void)remove_flow_profile(set, 0.0), std::invalid_argument);
}

TEST(VelocitySeries, AveragesTheStepsPerBin) {
  // Bin 0 (t < 2.5: frames 0..4): only track 1, v = -1/0.5 = -2. Bin 1 (frames 5..9): steps of
  // track 1 (frames 5..8) and track 2 (frames 5..9): (4 (-2) + 5 (-4)) / 9.
  const VelocitySeries s = vertical_velocity_series(two_tracks(), 2.5);
  ASSERT_GE(s.vy.size(), 2u);
  EXPECT_NEAR(s.vy[0], -2.0, kRounding);
  EXPECT_NEAR(s.vy[1], (4 * -2.0 + 5 * -4.0) / 9.0, kRounding);
}

TEST(StationaryTime, FindsTheEndOfTheTransient) {
  VelocitySeries s;
  for (int b = 0; b < 20; ++b) {
    s.t_start.push_back(b);
    s.t_end.push_back(b + 1);
    // A ramp over the first 4 bins, then a plateau with +-1% wiggle (inside the 10% band).
    s.vy.push_back(b < 4 ? -0.25 * b : -1.0 + 0.01 * ((b % 2) ? 1 : -1));
    s.steps.push_back(100);
  }
  bool resolvable = false;
  EXPECT_NEAR(stationary_time(s, 20.0, &resolvable), 4.0, kRounding);
  EXPECT_TRUE(resolvable);
  // Late noise of +-20% (3 sd = 60% > 30%): the transient cannot be resolved.
  VelocitySeries noisy = s;
  for (int b = 10; b < 20; ++b) noisy.vy[static_cast<std::size_t>(b)] = (b % 2) ? -0.8 : -1.2;
  (void)stationary_time(noisy, 20.0, &resolvable);
  EXPECT_FALSE(resolvable);
  // A flow that stops (a jam) is never stationary.
  for (int b = 10; b < 20; ++b) s.vy[static_cast<std::size_t>(b)] = 0.0;
  EXPECT_NEAR(stationary_time(s, 20.0), 20.0, kRounding);
}

}  // namespace
}  // namespace anomdiff::validation
