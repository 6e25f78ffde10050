// With two threads or more, analyse_tracks fits x and y side by side, each axis on its share of
// the threads (stats/fit_analysis.cpp). The claim is that the results are those of one axis
// after the other on one thread, to the bit, whatever the thread count; and that an error is
// the one the axes in turn would give (the first failing axis's).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/errors.hpp"
#include "stats/fit_analysis.hpp"
#include "stats/synthetic_tracks.hpp"
#include "tests/testing/expect_same_axis.hpp"

namespace anomdiff::stats {
namespace {

void expect_thread_counts_agree(MsdKind kind) {
  // Drifting tracks (the drift is removed per component before the axes split), 25 000
  // time-averaged displacements an axis: both the likelihood's blocks and the bootstrap's
  // resamples have work for every thread.
  const TrackSet tracks = brownian_tracks(300, 90, 0.5, 0.1, 23);
  FitOptions s;
  s.kind = kind;
  s.bootstrap = 24;
  s.gamma_resamples = 100;
  s.threads = 1;
  const FitAnalysis one = analyse_tracks(tracks, s);
  for (int threads : {2, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    s.threads = threads;
    const FitAnalysis many = analyse_tracks(tracks, s);
    ASSERT_EQ(one.axes.size(), 2u);
    ASSERT_EQ(many.axes.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) expect_same_axis(one.axes[i], many.axes[i]);
  }
}

TEST(SideBySideAxes, AgingFitIsTheFitOfTheAxesInTurnToTheBit) {
  expect_thread_counts_agree(MsdKind::kAging);
}

TEST(SideBySideAxes, TimeAveragedFitIsTheFitOfTheAxesInTurnToTheBit) {
  expect_thread_counts_agree(MsdKind::kTimeAveraged);
}

// A displacement lag longer than every track fails on both axes: the error names x, as one axis
// after the other would.
TEST(SideBySideAxes, AnErrorOfBothAxesIsTheFirstAxis) {
  const TrackSet tracks = brownian_tracks(50, 40, 0.5, 0.1, 5);
  FitOptions s;
  s.bootstrap = 0;
  s.displacement_lag = 100;
  for (int threads : {1, 2}) {
    s.threads = threads;
    try {
      (void)analyse_tracks(tracks, s);
      ADD_FAILURE() << "threads " << threads << ": no error";
    } catch (const InvalidParameter& e) {
      EXPECT_NE(std::string(e.what()).find("on axis x"), std::string::npos)
          << "threads " << threads << ": " << e.what();
    }
  }
}

// Progress lines come from both axes' threads; each is told whole, and every stage of both
// axes is told.
TEST(SideBySideAxes, TellsEveryStageOfBothAxes) {
  const TrackSet tracks = brownian_tracks(50, 40, 0.5, 0.1, 5);
  FitOptions s;
  s.bootstrap = 0;
  s.threads = 2;
  std::vector<std::string> stages;
  s.progress = [&stages](const std::string& stage) { stages.push_back(stage); };
  (void)analyse_tracks(tracks, s);
  for (const char* axis : {"axis x: ", "axis y: "}) {
    int told = 0;
    for (const std::string& stage : stages) told += stage.rfind(axis, 0) == 0 ? 1 : 0;
    EXPECT_EQ(told, 2) << axis;  // MSD and gamma; the q fit
  }
}

}  // namespace
}  // namespace anomdiff::stats
