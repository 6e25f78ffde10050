// A large file is fitted one coordinate at a time (FitOptions::one_axis_from_bytes): each axis
// reads the file anew keeping its coordinate only (ReadOptions::one_axis). The claim is that the
// results are those of one read of both, to the bit; checked here on drifting tracks with gaps,
// with the track bootstrap, for both MSD kinds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/errors.hpp"
#include "stats/fit_analysis.hpp"
#include "stats/synthetic_tracks.hpp"
#include "stats/trajectory_reader.hpp"
#include "tests/testing/expect_same_axis.hpp"

namespace anomdiff::stats {
namespace {

// Brownian tracks with a drift (so that its removal matters), written as our CSV with every
// 7th particle missing frames 20..24 (gaps: split tracks) and every 11th absent before frame 5.
std::filesystem::path write_csv(const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("anomdiff-one-axis-" + name + std::to_string(getpid()));
  const TrackSet set = brownian_tracks(120, 70, 0.5, 0.1, 17);
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "id,t,x,y\n");
  for (long k = 0; k < 70; ++k) {
    for (const Track& t : set.tracks) {
      if (t.id % 7 == 0 && k >= 20 && k < 25) continue;
      if (t.id % 11 == 0 && k < 5) continue;
      const auto i = static_cast<std::size_t>(k);
      std::fprintf(f, "%ld,%.17g,%.17g,%.17g\n", t.id, 0.1 * static_cast<double>(k),
                   t.x[i] + 0.03 * static_cast<double>(k), t.y[i] - 0.05 * static_cast<double>(k));
    }
  }
  std::fclose(f);
  return path;
}

void expect_one_axis_read_is_a_read_of_both(MsdKind kind) {
  const std::filesystem::path csv = write_csv(msd_kind_name(kind));
  FitOptions both;
  both.kind = kind;
  both.bootstrap = 40;
  both.gamma_resamples = 200;
  both.threads = 2;
  both.one_axis_from_bytes = std::uintmax_t{1} << 60;  // never
  FitOptions one = both;
  one.one_axis_from_bytes = 0;  // always
  const FitAnalysis a = analyse_trajectories(csv, both);
  const FitAnalysis b = analyse_trajectories(csv, one);
  std::filesystem::remove(csv);
  EXPECT_EQ(a.read_passes, 1);
  EXPECT_EQ(b.read_passes, 2);
  EXPECT_GT(a.read.splits_at_gaps, 0);  // the gaps above split tracks
  EXPECT_EQ(a.read.splits_at_gaps, b.read.splits_at_gaps);
  EXPECT_EQ(a.read.samples_kept, b.read.samples_kept);
  EXPECT_EQ(a.tracks, b.tracks);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_NE(a.drift.vx, 0.0);
  EXPECT_EQ(a.drift.vx, b.drift.vx);
  EXPECT_EQ(a.drift.vy, b.drift.vy);
  EXPECT_EQ(a.displacement_lag, b.displacement_lag);
  ASSERT_EQ(a.axes.size(), 2u);
  ASSERT_EQ(b.axes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(axis_name(a.axes[i].axis));
    EXPECT_EQ(a.axes[i].axis, b.axes[i].axis);
    expect_same_axis(a.axes[i], b.axes[i]);
  }
}

TEST(OneAxisRead, AgingFitIsTheFitOfOneReadOfBothToTheBit) {
  expect_one_axis_read_is_a_read_of_both(MsdKind::kAging);
}

TEST(OneAxisRead, TimeAveragedFitIsTheFitOfOneReadOfBothToTheBit) {
  expect_one_axis_read_is_a_read_of_both(MsdKind::kTimeAveraged);
}

TEST(OneAxisRead, KeepsOnlyTheNamedCoordinateOfTheSameTracks) {
  const std::filesystem::path csv = write_csv("tracks");
  ReadOptions both;
  ReadOptions only_y;
  only_y.one_axis = Axis::kY;
  const TrackSet a = read_trajectories(csv, both);
  const TrackSet b = read_trajectories(csv, only_y);
  std::filesystem::remove(csv);
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].id, b.tracks[i].id);
    EXPECT_EQ(a.tracks[i].first_frame, b.tracks[i].first_frame);
    EXPECT_EQ(a.tracks[i].size(), b.tracks[i].size());
    EXPECT_TRUE(b.tracks[i].x.empty());
    EXPECT_EQ(a.tracks[i].y, b.tracks[i].y);
  }
  EXPECT_EQ(a.sample_count(), b.sample_count());
}

TEST(OneAxisRead, RefusesAJumpLimitThatNeedsBothCoordinates) {
  ReadOptions r;
  r.one_axis = Axis::kX;
  r.max_jump = 2.0;
  EXPECT_THROW(validate(r), InvalidParameter);
}

TEST(OneAxisRead, ReadsOnceWhereBothAreNeededAtOnce) {
  const std::filesystem::path csv = write_csv("flow");
  FitOptions f;
  f.bootstrap = 0;
  f.one_axis_from_bytes = 0;
  f.local_flow_cell = 5.0;  // cells of (x, y)
  const FitAnalysis local = analyse_trajectories(csv, f);
  f.local_flow_cell = 0.0;
  f.read.max_jump = 100.0;  // a jump's length needs dx and dy
  const FitAnalysis jumps = analyse_trajectories(csv, f);
  std::filesystem::remove(csv);
  EXPECT_EQ(local.read_passes, 1);
  EXPECT_EQ(jumps.read_passes, 1);
}

}  // namespace
}  // namespace anomdiff::stats
