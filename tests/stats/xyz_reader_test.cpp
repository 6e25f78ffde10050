// The extended / plain XYZ reader (stats/xyz_reader.cpp), through read_trajectories.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "stats/input_error.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats {
namespace {

TrackSet read(const std::string& text, ReadOptions options = {}, ReadSummary* summary = nullptr) {
  std::istringstream in(text);
  return read_trajectories(in, "t.xyz", options, summary);
}

std::string error_of(const std::string& text, ReadOptions options = {}) {
  try {
    (void)read(text, options);
  } catch (const TrajectoryInputError& e) {
    return e.what();
  }
  return "";
}

// Two frames as OVITO writes them: ids out of row order, Time= in the comment.
const char* kExtended =
    "2\n"
    "Lattice=\"10 0 0 0 10 0 0 0 1\" Properties=species:S:1:pos:R:3:id:I:1 Time=0.5 "
    "pbc=\"F F F\"\n"
    "Ar 1.0 2.0 0.0 7\n"
    "Ar 3.0 4.0 0.0 8\n"
    "2\n"
    "Lattice=\"10 0 0 0 10 0 0 0 1\" Properties=species:S:1:pos:R:3:id:I:1 Time=1.0 "
    "pbc=\"F F F\"\n"
    "Ar 3.5 4.5 0.0 8\n"
    "Ar 1.5 2.5 0.0 7\n";

TEST(XyzReader, ExtendedXyzGivesTheSameTracksAsOurCsv) {
  ReadSummary summary;
  const TrackSet s = read(kExtended, {}, &summary);
  const TrackSet csv = [] {
    std::istringstream in("id,t,x,y\n7,0.5,1,2\n8,0.5,3,4\n8,1,3.5,4.5\n7,1,1.5,2.5\n");
    return read_trajectories(in, "t.csv", {});
  }();
  EXPECT_EQ(summary.format, TrajectoryFormat::kXyz);
  EXPECT_EQ(summary.samples_read, 4);
  ASSERT_EQ(s.tracks.size(), csv.tracks.size());
  EXPECT_EQ(s.t0, 0.5);
  EXPECT_EQ(s.frame_dt, 0.5);
  for (std::size_t i = 0; i < s.tracks.size(); ++i) {
    EXPECT_EQ(s.tracks[i].id, csv.tracks[i].id);
    EXPECT_EQ(s.tracks[i].x, csv.tracks[i].x);
    EXPECT_EQ(s.tracks[i].y, csv.tracks[i].y);
  }
}

TEST(XyzReader, PlainXyzIdentifiesAtomsByRowAndTimesByFrameAndDt) {
  ReadOptions options;
  options.dt = 0.25;
  const TrackSet s = read(
      "2\nframe 0\nC 0 0 0\nO 1 1 1\n2\nframe 1\nC 0.1 0 0\nO 1.2 1 1\n"
      "2\nframe 2\nC 0.3 0 0\nO 1.1 1 1\n",
      options);
  ASSERT_EQ(s.tracks.size(), 2u);
  EXPECT_EQ(s.frame_dt, 0.25);
  EXPECT_EQ(s.tracks[0].id, 1);
  EXPECT_EQ(s.tracks[1].x, (std::vector<double>{1.0, 1.2, 1.1}));
}

TEST(XyzReader, PositionsMayComeInAnyColumnAndTwoDimensions) {
  const TrackSet s = read(
      "1\nProperties=id:I:1:species:S:1:vel:R:2:pos:R:2 Timestep=10\n3 H 9 9 1.5 2.5\n"
      "1\nProperties=id:I:1:species:S:1:vel:R:2:pos:R:2 Timestep=20\n3 H 9 9 1.75 2.5\n"
      "1\nProperties=id:I:1:species:S:1:vel:R:2:pos:R:2 Timestep=30\n3 H 9 9 2 2.5\n"
      "1\nProperties=id:I:1:species:S:1:vel:R:2:pos:R:2 Timestep=40\n4 H 9 9 0 0\n"
      "1\nProperties=id:I:1:species:S:1:vel:R:2:pos:R:2 Timestep=50\n4 H 9 9 0 1\n");
  ASSERT_EQ(s.tracks.size(), 2u);  // id 3 for three frames, id 4 for two
  EXPECT_EQ(s.frame_dt, 10.0);     // Timestep times --dt (1)
  EXPECT_EQ(s.tracks[0].x, (std::vector<double>{1.5, 1.75, 2.0}));
}

TEST(XyzReader, BadInputNamesTheLine) {
  EXPECT_EQ(error_of("2\nProperties=species:S:1:vel:R:3\nH 0 0 0\nH 1 1 1\n"),
            "t.xyz:2: Properties='species:S:1:vel:R:3' has no positions (pos:R:3)");
  EXPECT_EQ(error_of("2\nx\nH 0 0 0\nH 1 1\n"), "t.xyz:4: expected 4 columns, found 3");
  EXPECT_EQ(error_of("1\nx\nH 0 nan 0\n1\nx\nH 0 0 0\n").substr(0, 10), "t.xyz:3: y");
  EXPECT_NE(error_of("2\nx\nH 0 0 0\nH 1 1 1\n3\nx\nH 0 0 0\nH 1 1 1\nH 2 2 2\n")
                .find("t.xyz:5: frame 2 has 3 atoms, the first had 2"),
            std::string::npos);
  EXPECT_EQ(error_of("1\nTime=0\nH 0 0 0\n1\nx\nH 0 0 0\n"),
            "t.xyz:5: frame 2 has no Time= unlike the first frame");
  EXPECT_EQ(error_of("1\nProperties=\"species:S:1:pos:R:3\nH 0 0 0\n"),
            "t.xyz:2: extended XYZ comment: the value of 'Properties' has no closing \"");
  EXPECT_EQ(error_of("1\nx\nH 0 0 0\nnot a count\nx\n"),
            "t.xyz:4: expected the number of atoms of a frame, found 'not a count'");
}

TEST(XyzReader, ATruncatedLastFrameIsAWarningOrWithStrictAnError) {
  const std::string text = "2\nx\nH 0 0 0\nH 5 0 0\n2\nx\nH 1 0 0\nH 6 0 0\n";
  ReadSummary summary;
  const TrackSet s = read(text + "2\nx\nH 3 0 0\n", {}, &summary);  // the third frame cut
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_NE(summary.warnings[0].find("the last frame has 1 of 2 atoms"), std::string::npos);
  EXPECT_EQ(s.n_frames, 2);
  ReadOptions strict;
  strict.strict = true;
  EXPECT_NE(error_of(text + "2\nx\nH 3 0 0\n", strict).find("(ReadOptions.strict)"),
            std::string::npos);
}

}  // namespace
}  // namespace anomdiff::stats
