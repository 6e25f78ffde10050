#include "stats/trajectory_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "stats/msd.hpp"

namespace anomdiff::stats {
namespace {

TrackSet read(const std::string& text, ReadOptions options = {}, ReadSummary* summary = nullptr) {
  std::istringstream in(text);
  return read_trajectories(in, "test.dat", options, summary);
}

// The message of the TrajectoryInputError the text raises ("" if none).
std::string error_of(const std::string& text, ReadOptions options = {}) {
  try {
    (void)read(text, options);
  } catch (const TrajectoryInputError& e) {
    return e.what();
  }
  return "";
}

const char* kOurCsv =
    "id,t,x,y\n"
    "1,0,0.0,0.0\n"
    "2,0,5.0,5.0\n"
    "1,0.5,0.1,0.2\n"
    "2,0.5,5.5,4.5\n"
    "1,1.0,0.3,0.1\n"
    "2,1.0,6.0,4.0\n";

TEST(TrajectoryReader, ReadsOurCsvIntoTracksOnTheFrameGrid) {
  ReadSummary summary;
  const TrackSet s = read(kOurCsv, {}, &summary);
  EXPECT_EQ(summary.format, TrajectoryFormat::kCsv);
  ASSERT_EQ(s.tracks.size(), 2u);
  EXPECT_EQ(s.n_frames, 3);
  EXPECT_EQ(s.frame_dt, 0.5);
  EXPECT_EQ(s.tracks[0].id, 1);
  EXPECT_EQ(s.tracks[0].x, (std::vector<double>{0.0, 0.1, 0.3}));
  EXPECT_EQ(s.tracks[1].y, (std::vector<double>{5.0, 4.5, 4.0}));
}

TEST(TrajectoryReader, AcceptsColumnsInAnyOrderAnOptionalZAndWindowsLineEnds) {
  const TrackSet s = read("t,x,z,y,id\r\n0,1,9,2,7\r\n1,1.5,9,2.5,7\r\n0,0,9,0,8\r\n1,1,9,1,8\r\n");
  ASSERT_EQ(s.tracks.size(), 2u);
  EXPECT_EQ(s.tracks[0].id, 7);
  EXPECT_EQ(s.tracks[0].y, (std::vector<double>{2.0, 2.5}));
}

TEST(TrajectoryReader, ReadsTrackpyCsvWithAnIndexColumnAndExtraColumns) {
  ReadOptions o;
  o.dt = 0.25;
  ReadSummary summary;
  const TrackSet s = read(
      ",y,x,mass,size,frame,particle\n"
      "0,2.0,1.0,10,1.1,0,3\n"
      "1,5.0,4.0,10,1.1,0,4\n"
      "2,2.5,1.5,11,1.2,1,3\n"
      "3,5.5,4.5,12,1.2,1,4\n",
      o, &summary);
  EXPECT_EQ(summary.format, TrajectoryFormat::kTrackpy);
  ASSERT_EQ(s.tracks.size(), 2u);
  EXPECT_EQ(s.frame_dt, 0.25);  // time = frame * dt
  EXPECT_EQ(s.tracks[0].id, 3);
  EXPECT_EQ(s.tracks[0].x, (std::vector<double>{1.0, 1.5}));
  EXPECT_EQ(s.tracks[1].y, (std::vector<double>{5.0, 5.5}));
}

// Two frames of a custom dump, atoms unsorted, the atom count changing, with ITEM: TIME.
const char* kDump =
    "ITEM: TIME\n0\nITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\n"
    "ITEM: BOX BOUNDS pp pp pp\n0 10\n0 20\n-0.5 0.5\n"
    "ITEM: ATOMS type yu id xu vx\n"
    "1 5.0 2 5.0 0\n1 0.0 1 0.0 0\n1 9.0 3 9.0 0\n"
    "ITEM: TIME\n0.5\nITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n2\n"
    "ITEM: BOX BOUNDS pp pp pp\n0 10\n0 20\n-0.5 0.5\n"
    "ITEM: ATOMS type yu id xu vx\n"
    "1 4.5 2 5.5 0\n1 0.2 1 0.1 0\n"
    "ITEM: TIME\n1.0\nITEM: TIMESTEP\n2000\nITEM: NUMBER OF ATOMS\n2\n"
    "ITEM: BOX BOUNDS pp pp pp\n0 10\n0 20\n-0.5 0.5\n"
    "ITEM: ATOMS type yu id xu vx\n"
    "1 0.1 1 0.3 0\n1 4.0 2 6.0 0\n";

TEST(TrajectoryReader, ReadsALammpsDumpWithUnsortedRowsAndAChangingAtomCount) {
  ReadSummary summary;
  const TrackSet s = read(kDump, {}, &summary);
  EXPECT_EQ(summary.format, TrajectoryFormat::kLammps);
  ASSERT_EQ(s.tracks.size(), 2u);  // atom 3 appears once: too short for a displacement
  EXPECT_EQ(summary.dropped_short_tracks, 1);
  EXPECT_EQ(s.tracks[0].x, (std::vector<double>{0.0, 0.1, 0.3}));
  EXPECT_EQ(s.tracks[1].y, (std::vector<double>{5.0, 4.5, 4.0}));
}

TEST(TrajectoryReader, CsvAndDumpOfTheSameDataGiveIdenticalResults) {
  const TrackSet a = read(kOurCsv);
  const TrackSet b = read(kDump);
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  EXPECT_EQ(a.t0, b.t0);
  EXPECT_EQ(a.frame_dt, b.frame_dt);
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].id, b.tracks[i].id);
    EXPECT_EQ(a.tracks[i].first_frame, b.tracks[i].first_frame);
    EXPECT_EQ(a.tracks[i].x, b.tracks[i].x);
    EXPECT_EQ(a.tracks[i].y, b.tracks[i].y);
  }
  for (MsdKind kind : {MsdKind::kAging, MsdKind::kTimeAveraged}) {
    MsdOptions o;
    o.kind = kind;
    EXPECT_EQ(compute_msd(a, Axis::kY, o).msd, compute_msd(b, Axis::kY, o).msd);
  }
}

TEST(TrajectoryReader, TakesTimeAsStepTimesDtWithoutAnItemTime) {
  ReadOptions o;
  o.dt = 1e-4;
  const std::string dump =
      "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id x y\n1 0.1 0.1\n2 0.5 0.5\n"
      "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id x y\n1 0.2 0.1\n2 0.6 0.5\n";
  ReadSummary summary;
  const TrackSet s = read(dump, o, &summary);
  EXPECT_EQ(s.t0, 100 * 1e-4);
  EXPECT_EQ(s.frame_dt, 200 * 1e-4 - 100 * 1e-4);
  EXPECT_TRUE(summary.warnings.empty());  // ff ff ff: x and y are not periodic, nothing wraps
}

// Wrapped positions without image flags are worth a warning only where a boundary is
// periodic (the silo's own dumps are "ff ff pp": no warning).
TEST(TrajectoryReader, WarnsOfWrappedPositionsOnlyInAPeriodicBox) {
  auto dump = [](const std::string& flags) {
    const std::string head =
        "ITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS " + flags + "\n0 1\n0 1\n0 1\n";
    return "ITEM: TIMESTEP\n100\n" + head + "ITEM: ATOMS id x y\n1 0.1 0.1\n2 0.5 0.5\n" +
           "ITEM: TIMESTEP\n200\n" + head + "ITEM: ATOMS id x y\n1 0.2 0.1\n2 0.6 0.5\n";
  };
  ReadOptions o;
  o.dt = 1e-4;
  for (const auto& [flags, warnings] : {std::pair<std::string, std::size_t>{"pp pp pp", 1},
                                        {"ff pp pp", 1},
                                        {"ff ff pp", 0},
                                        {"fs fm pp", 0},
                                        {"", 1}}) {
    ReadSummary summary;
    (void)read(dump(flags), o, &summary);
    EXPECT_EQ(summary.warnings.size(), warnings) << "BOX BOUNDS " << flags;
    if (warnings > 0 && !summary.warnings.empty()) {
      EXPECT_NE(summary.warnings[0].find("periodic"), std::string::npos);
    }
  }
}

// The fuzzer's heap-use-after-free (tests/stats/fuzz/corpus/auto/regression_box_*): the
// boundary styles were read from views of the header line after the box rows had refilled the
// line buffer. A header line longer than the buffer's first chunk forces that refill.
TEST(TrajectoryReader, DecidesTheBoundaryStylesBeforeReadingTheBoxRows) {
  const std::string head = "ITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff pp" +
                           std::string(300000, ' ') + "\n0 1\n0 1\n0 1\n";
  const std::string text = "ITEM: TIMESTEP\n100\n" + head +
                           "ITEM: ATOMS id x y\n1 0.1 0.1\n2 0.5 0.5\n" + "ITEM: TIMESTEP\n200\n" +
                           head + "ITEM: ATOMS id x y\n1 0.2 0.1\n2 0.6 0.5\n";
  ReadOptions o;
  o.dt = 1e-4;
  ReadSummary summary;
  const TrackSet s = read(text, o, &summary);
  EXPECT_EQ(s.tracks.size(), 2u);
  EXPECT_TRUE(summary.warnings.empty());  // ff ff pp: not periodic in x and y
}

TEST(TrajectoryReader, ConvertsScaledCoordinatesInATriclinicBox) {
  // Tilt xy = 2: bounds of the enclosing box are xlo_bound = 0 + min(0, 2) = 0,
  // xhi_bound = 10 + 2; the cell is x in [0, 10], y in [0, 5], x = xlo + xs lx + ys xy.
  const std::string frame_head =
      "ITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS xy xz yz pp pp pp\n0 12 2\n0 5 0\n-1 1 0\n"
      "ITEM: ATOMS id xs ys zs\n";
  const TrackSet s = read("ITEM: TIMESTEP\n0\n" + frame_head + "1 0.5 0.5 0.5\n2 0.1 0.2 0.5\n" +
                          "ITEM: TIMESTEP\n1\n" + frame_head + "1 0.6 0.4 0.5\n2 0.1 0.2 0.5\n");
  ASSERT_EQ(s.tracks.size(), 2u);
  constexpr double kRounding = 1e-14;  // a few ulps of the products and sums
  EXPECT_NEAR(s.tracks[0].x[0], 0.5 * 10 + 0.5 * 2, kRounding);
  EXPECT_NEAR(s.tracks[0].y[0], 0.5 * 5, kRounding);
  EXPECT_NEAR(s.tracks[0].x[1], 0.6 * 10 + 0.4 * 2, kRounding);
}

TEST(TrajectoryReader, UnwrapsWithImageFlags) {
  const std::string head =
      "ITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 10\n0 10\n0 1\nITEM: ATOMS id x y ix "
      "iy\n";
  const TrackSet s = read("ITEM: TIMESTEP\n0\n" + head + "1 9.9 1 0 0\n2 1 1 0 0\n" +
                          "ITEM: TIMESTEP\n1\n" + head + "1 0.1 1 1 0\n2 1 1 0 0\n");
  constexpr double kRounding = 1e-14;  // 0.1 + 10 in binary
  EXPECT_NEAR(s.tracks[0].x[1], 10.1, kRounding);
}

TEST(TrajectoryReader, SplitsTracksAtGapsAndAtLongJumps) {
  ReadOptions o;
  o.max_jump = 1.0;
  ReadSummary summary;
  const TrackSet s = read(
      "id,t,x,y\n"
      "1,0,0,0\n1,1,0.1,0\n1,2,0.2,0\n1,4,0.3,0\n1,5,0.4,0\n"              // gap at t = 3
      "2,0,0,0\n2,1,0.5,0\n2,2,5.0,0\n2,3,5.1,0\n2,4,5.2,0\n2,5,5.3,0\n",  // jump 0.5 -> 5.0
      o, &summary);
  EXPECT_EQ(summary.splits_at_gaps, 1);
  EXPECT_EQ(summary.splits_at_jumps, 1);
  ASSERT_EQ(s.tracks.size(), 4u);
  EXPECT_EQ(s.tracks[1].first_frame, 4);
  EXPECT_EQ(s.tracks[3].first_frame, 2);
  EXPECT_EQ(s.tracks[3].size(), 4);
}

TEST(TrajectoryReader, KeepsOnlyTheWindow) {
  ReadOptions o;
  o.window = parse_window("-1:1,-1:1");
  const TrackSet s = read("id,t,x,y\n1,0,0,0\n1,1,0.5,0\n1,2,3,0\n2,0,0,0\n2,1,0,0.5\n", o);
  ASSERT_EQ(s.tracks.size(), 2u);
  EXPECT_EQ(s.tracks[0].size(), 2);
}

// --- every bad-input class names file and line ------------------------------------------------

TEST(TrajectoryReaderErrors, MalformedDumpLine) {
  EXPECT_EQ(error_of("ITEM: TIMESTEP\n0\nhello\n"),
            "test.dat:3: expected an 'ITEM:' line, found 'hello'");
}

TEST(TrajectoryReaderErrors, WrongColumnCount) {
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,0\n1,1,0\n"),
            "test.dat:3: wrong column count: 3 fields, the header has 4");
}

TEST(TrajectoryReaderErrors, NonNumericToken) {
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,0\n1,1,abc,0\n"),
            "test.dat:3: column 'x' = 'abc': not a number");
}

TEST(TrajectoryReaderErrors, NaNAndInfinity) {
  EXPECT_EQ(error_of("id,t,x,y\n1,0,nan,0\n"),
            "test.dat:2: column 'x' = 'nan': NaN or infinity is not a valid coordinate or time");
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,-inf\n"),
            "test.dat:2: column 'y' = '-inf': NaN or infinity is not a valid coordinate or time");
}

TEST(TrajectoryReaderErrors, EmptyFileAndHeaderOnly) {
  EXPECT_EQ(error_of(""), "test.dat: empty file");
  EXPECT_EQ(error_of("\n  \n"), "test.dat: empty file");
  EXPECT_EQ(error_of("id,t,x,y\n"), "test.dat:1: no data rows (empty file or header only)");
}

TEST(TrajectoryReaderErrors, TruncatedLastFrameIsDroppedWithAWarningOrRefusedWhenStrict) {
  const std::string cut = std::string(kDump).substr(0, std::string(kDump).size() - 10);
  ReadSummary summary;
  const TrackSet s = read(cut, {}, &summary);
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_NE(summary.warnings[0].find("truncated last frame"), std::string::npos);
  EXPECT_EQ(s.n_frames, 2);  // the third frame is gone
  ReadOptions strict;
  strict.strict = true;
  EXPECT_EQ(error_of(cut, strict).rfind("test.dat:28: truncated last frame", 0), 0u)
      << error_of(cut, strict);
  // A CSV whose last line was cut mid-row.
  ReadSummary csv_summary;
  (void)read("id,t,x,y\n1,0,0,0\n2,0,1,1\n1,1,0,0\n2,1,1,1\n2,2,1", {}, &csv_summary);
  EXPECT_EQ(csv_summary.warnings.size(), 1u);
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,0\n2,0,1,1\n1,1,0,0\n2,1,1,1\n2,2,1", strict),
            "test.dat:6: wrong column count: 3 fields, the header has 4 (ReadOptions.strict)");
}

// The CSV reader hands a batch the fast path took whole to the collector while it reads and
// parses the next (16384 lines); an error in the earlier batch must still win over a later
// line's read error, as in a row-by-row read.
TEST(TrajectoryReaderErrors, AnEarlierBatchsErrorComesBeforeALaterLinesReadError) {
  std::string text = "id,t,x,y\n";
  for (int i = 0; i < 20000; ++i)
    text += std::to_string(i % 2 + 1) + "," + std::to_string(i / 2) + ",0.5,0.25\n";
  text += "1,0,0.5,0.25\n";                  // line 20002 repeats line 2's (id, t)
  text += std::string(2 << 20, '7') + "\n";  // a line over the 1 MiB bound, in the next batch
  text += "2,9999999,0,0\n";
  EXPECT_EQ(error_of(text),
            "test.dat:20002: time decreases for id 1: t = 0 after t = 9999 at line 20000");
  // And with the duplicate in the first batch and the long line in the second.
  std::string early = "id,t,x,y\n1,0,0,0\n1,0,1,1\n";
  for (int i = 0; i < 20000; ++i) early += "2," + std::to_string(i) + ",0,0\n";
  early += std::string(2 << 20, '7') + "\n";
  EXPECT_EQ(error_of(early), "test.dat:3: duplicated (id, t) = (1, 0), first seen at line 2");
}

TEST(TrajectoryReaderErrors, DuplicatedIdAndTime) {
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,0\n1,0,1,1\n"),
            "test.dat:3: duplicated (id, t) = (1, 0), first seen at line 2");
  const std::string frame =
      "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id xu yu\n1 0 0\n1 0 0\n";
  EXPECT_EQ(error_of(frame), "test.dat:11: duplicated (id, t) = (1, 5), first seen at line 10");
}

TEST(TrajectoryReaderErrors, DecreasingTime) {
  EXPECT_EQ(error_of("id,t,x,y\n1,1,0,0\n1,0,1,1\n"),
            "test.dat:3: time decreases for id 1: t = 0 after t = 1 at line 2");
  const std::string head =
      "ITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id xu yu\n1 0 0\n";
  EXPECT_EQ(error_of("ITEM: TIMESTEP\n5\n" + head + "ITEM: TIMESTEP\n3\n" + head),
            "test.dat:12: TIMESTEP decreases: TIMESTEP 3 after TIMESTEP 5 in the frame before");
}

// Issue 14, item 13: steps are compared as integers. Near 2^63 two different steps give the
// same double t = step x dt (the spacing of doubles there is 2048): not a "duplicated frame".
TEST(TrajectoryReaderErrors, TimestepsNear2To63) {
  const std::string head =
      "ITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id xu yu\n1 0 0\n";
  const std::string a = "ITEM: TIMESTEP\n9223372036854775000\n" + head;
  const std::string b = "ITEM: TIMESTEP\n9223372036854775001\n" + head;
  const std::string message = error_of(a + b);
  EXPECT_EQ(message.rfind("test.dat:12: TIMESTEP 9223372036854775001 after TIMESTEP "
                          "9223372036854775000 gives the same time t = step x dt = ",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("too large for a double to tell their times apart"), std::string::npos);
  EXPECT_EQ(error_of(b + b),
            "test.dat:12: duplicated frame: TIMESTEP 9223372036854775001 after TIMESTEP "
            "9223372036854775001 in the frame before");
}

// Issue 14, item 9: magnitudes whose squares overflow are refused at input, naming the line.
TEST(TrajectoryReaderErrors, MagnitudeAbove1e100) {
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,0\n1,1,1e308,0\n2,0,0,0\n2,1,0,0\n"),
            "test.dat:3: column 'x' = '1e308': magnitude above 1e100: squares of such values "
            "overflow a double");
  EXPECT_NE(error_of("id,t,x,y\n1,0,0,0\n1,1e101,0,0\n").find("test.dat:3: column 't'"),
            std::string::npos);
}

// Issue 14, item 10: a NUL byte quoted from the input is spelled \x00, not the message's end.
TEST(TrajectoryReaderErrors, NulByteIsShown) {
  const std::string message = error_of(std::string("id,t,x,y\n1,0,1") + '\0' + "2,0\n1,1,0,0\n");
  EXPECT_NE(message.find("'1\\x002'"), std::string::npos) << message;
}

TEST(TrajectoryReaderErrors, SingleParticle) {
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,0\n1,1,1,1\n"),
            "test.dat:3: a single particle (id 1): the ensemble averages need at least two");
}

TEST(TrajectoryReaderErrors, SingleFrame) {
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,0\n2,0,1,1\n"),
            "test.dat:2: a single frame (t = 0): displacements need at least two");
}

TEST(TrajectoryReaderErrors, EmptyWindow) {
  ReadOptions o;
  o.window = parse_window("10:20,10:20");
  EXPECT_EQ(error_of(kOurCsv, o), "test.dat:7: empty window: none of the 6 samples lies inside it");
}

TEST(TrajectoryReaderErrors, TimesOffAUniformGrid) {
  EXPECT_EQ(error_of("id,t,x,y\n1,0,0,0\n1,1,0,0\n1,2.5,0,0\n2,0,0,0\n2,1,0,0\n")
                .rfind("test.dat:4: t = 2.5 is not on the frame grid", 0),
            0u);
}

TEST(TrajectoryReaderErrors, UndetectableFormatAndUnknownColumn) {
  EXPECT_EQ(error_of("a,b,c\n1,2,3\n").rfind("test.dat:1: cannot detect the format", 0), 0u);
  ReadOptions csv;
  csv.format = TrajectoryFormat::kCsv;
  EXPECT_EQ(error_of("id,t,x,y,w\n", csv).rfind("test.dat:1: unknown column 'w'", 0), 0u);
  EXPECT_EQ(error_of("id,t,x\n", csv), "test.dat:1: header lacks the column 'y' (csv format)");
}

TEST(TrajectoryReaderErrors, BadOptionsAndWindowText) {
  EXPECT_THROW((void)parse_window("1:0,0:1"), std::invalid_argument);
  EXPECT_THROW((void)parse_window("0:1"), std::invalid_argument);
  EXPECT_THROW((void)parse_format_name("pdb"), std::invalid_argument);
  ReadOptions o;
  o.dt = -1.0;
  EXPECT_THROW((void)read(kOurCsv, o), std::invalid_argument);
}

TEST(TrajectoryReader, ParsesNumbersIndependentlyOfTheLocale) {
  // std::from_chars ignores LC_NUMERIC; with a comma-decimal locale installed the global C
  // locale would make strtod stop at '.', so the same file must read the same under "C".
  const TrackSet s = read("id,t,x,y\n1,0,1.5e-3,+2.25\n1,1,0,0\n2,0,0,0\n2,1,0,0\n");
  EXPECT_EQ(s.tracks[0].x[0], 1.5e-3);
  EXPECT_EQ(s.tracks[0].y[0], 2.25);
}

}  // namespace
}  // namespace anomdiff::stats

namespace anomdiff::stats {
namespace {

TEST(TrajectoryReader, TheCliTestFilesInCsvAndDumpFormAreTheSameData) {
  // tests/stats/data/make_cli_data.py writes both from one set of numbers (dump: step * 0.01).
  ReadOptions dump_options;
  dump_options.dt = 0.01;
  const TrackSet csv =
      read_trajectories(std::filesystem::path("tests/stats/data/brownian.csv"), {});
  const TrackSet dump =
      read_trajectories(std::filesystem::path("tests/stats/data/brownian.dump"), dump_options);
  ASSERT_EQ(csv.tracks.size(), 40u);
  ASSERT_EQ(csv.tracks.size(), dump.tracks.size());
  EXPECT_EQ(csv.frame_dt, dump.frame_dt);
  for (std::size_t i = 0; i < csv.tracks.size(); ++i) {
    EXPECT_EQ(csv.tracks[i].x, dump.tracks[i].x);
    EXPECT_EQ(csv.tracks[i].y, dump.tracks[i].y);
  }
}

}  // namespace
}  // namespace anomdiff::stats

// --- the collector against a one-sample-at-a-time reference -----------------------------------

namespace anomdiff::stats {
namespace {

struct Sample {
  long id;
  long frame;
  double x, y;
};

// The tracks as the reader built them before it stored runs instead of per-sample times: every
// sample's time kept, tracks split where the step is not one frame or longer than max_jump.
// Independent of stats/sample_collector.cpp; times t = 0.1 frame (not exact in binary).
TrackSet reference_tracks(const std::vector<Sample>& samples, const ReadOptions& o) {
  std::map<long, std::vector<std::array<double, 3>>> by_id;
  std::set<double> times;
  for (const Sample& s : samples) {
    const double t = 0.1 * static_cast<double>(s.frame);
    times.insert(t);
    if (o.window && !o.window->contains(s.x, s.y)) continue;
    by_id[s.id].push_back({t, s.x, s.y});
  }
  double spacing = 1e300;
  for (auto it = std::next(times.begin()); it != times.end(); ++it) {
    spacing = std::min(spacing, *it - *std::prev(it));
  }
  const double t0 = *times.begin();
  TrackSet set;
  for (auto& entry : by_id) {
    // Named, not bound: clang before 16 cannot capture a structured binding in a lambda.
    const auto id = entry.first;
    auto& v = entry.second;
    std::sort(v.begin(), v.end());
    std::size_t start = 0;
    auto emit = [&](std::size_t end) {
      if (end - start < 2) return;
      Track t;
      t.id = id;
      t.first_frame = std::lround((v[start][0] - t0) / spacing);
      for (std::size_t i = start; i < end; ++i) {
        t.x.push_back(v[i][1]);
        t.y.push_back(v[i][2]);
      }
      set.tracks.push_back(std::move(t));
    };
    for (std::size_t i = 1; i < v.size(); ++i) {
      const double dx = v[i][1] - v[i - 1][1], dy = v[i][2] - v[i - 1][2];
      if (std::lround((v[i][0] - v[i - 1][0]) / spacing) != 1 ||
          dx * dx + dy * dy > o.max_jump * o.max_jump) {
        emit(i);
        start = i;
      }
    }
    emit(v.size());
  }
  set.frame_dt = spacing;
  return set;
}

// Random particles (ids small, negative or huge), frames missing at random, a few long jumps;
// written frame-major with the rows of each frame shuffled, or particle-major.
std::vector<Sample> random_samples(std::uint64_t seed, int particles, int frames) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<long> ids;
  for (int i = 0; i < particles; ++i) {
    const double r = u(rng);
    ids.push_back(r < 0.6 ? i + 1 : (r < 0.8 ? -7 - 3 * i : 1000000000000L + 11 * i));
  }
  std::vector<Sample> out;
  std::vector<double> x(particles, 0.0), y(particles, 0.0);
  for (int k = 0; k < frames; ++k) {
    std::vector<Sample> frame;
    for (int i = 0; i < particles; ++i) {
      x[static_cast<std::size_t>(i)] += u(rng) - 0.5 + (u(rng) < 0.01 ? 30.0 : 0.0);
      y[static_cast<std::size_t>(i)] += u(rng) - 0.5;
      if (u(rng) < 0.9) frame.push_back({ids[static_cast<std::size_t>(i)], k, x[i], y[i]});
    }
    std::shuffle(frame.begin(), frame.end(), rng);
    out.insert(out.end(), frame.begin(), frame.end());
  }
  if (seed % 2 == 1) {
    std::stable_sort(out.begin(), out.end(),
                     [](const Sample& a, const Sample& b) { return a.id < b.id; });
  }
  return out;
}

std::string as_csv(const std::vector<Sample>& samples) {
  std::ostringstream s;
  s.precision(17);
  s << "id,t,x,y\n";
  for (const Sample& v : samples) {
    s << v.id << ',' << 0.1 * static_cast<double>(v.frame) << ',' << v.x << ',' << v.y << '\n';
  }
  return s.str();
}

void expect_same_tracks(const TrackSet& got, const TrackSet& want) {
  ASSERT_EQ(got.tracks.size(), want.tracks.size());
  EXPECT_EQ(got.frame_dt, want.frame_dt);
  for (std::size_t i = 0; i < got.tracks.size(); ++i) {
    EXPECT_EQ(got.tracks[i].id, want.tracks[i].id) << "track " << i;
    EXPECT_EQ(got.tracks[i].first_frame, want.tracks[i].first_frame) << "track " << i;
    EXPECT_EQ(got.tracks[i].x, want.tracks[i].x) << "track " << i;
    EXPECT_EQ(got.tracks[i].y, want.tracks[i].y) << "track " << i;
  }
}

// Our CSV of `particles` x `frames` samples, frame-major or particle-major; positions printed
// with `long_from` or more significant digits from frame `long_from` on (so that the first
// two frames, from which the reader guesses the frames to come, are shorter or longer than
// the rest).
std::string grid_csv(int particles, int frames, bool frame_major, int long_from, bool long_first) {
  std::string out = "id,t,x,y\n";
  auto row = [&](int id, int f) {
    const bool long_row = (f >= long_from) != long_first;
    const double x = 0.25 * id + 0.001 * f, y = -0.5 * id + 0.002 * f;
    char line[128];
    std::snprintf(line, sizeof line, long_row ? "%d,%d,%.15f,%.15f\n" : "%d,%d,%.3f,%.3f\n", id, f,
                  x, y);
    out += line;
  };
  for (int a = 0; a < (frame_major ? frames : particles); ++a) {
    for (int b = 0; b < (frame_major ? particles : frames); ++b) {
      if (frame_major)
        row(b + 1, a);
      else
        row(a + 1, b);
    }
  }
  return out;
}

TEST(TrajectoryReader, FrameMajorCsvGivesTheSameTracksWhateverItsFirstFramesSuggest) {
  // The reader sizes each particle's arrays from the first two frames of a frame-major file:
  // too many frames guessed (short first rows), too few (long first rows), or no guess
  // (particle-major rows). Every order gives the same tracks, and no track keeps more than an
  // eighth of spare capacity (the memory bound of the collector, stats/sample_collector.hpp).
  constexpr int kParticles = 40, kFrames = 600;
  for (const bool long_first : {false, true}) {
    const TrackSet guessed = read(grid_csv(kParticles, kFrames, true, 2, long_first));
    const TrackSet unguessed = read(grid_csv(kParticles, kFrames, false, 2, long_first));
    ASSERT_EQ(guessed.tracks.size(), static_cast<std::size_t>(kParticles));
    ASSERT_EQ(unguessed.tracks.size(), guessed.tracks.size());
    for (std::size_t i = 0; i < guessed.tracks.size(); ++i) {
      const Track& a = guessed.tracks[i];
      const Track& b = unguessed.tracks[i];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.first_frame, b.first_frame);
      EXPECT_EQ(a.x, b.x) << "long first rows: " << long_first << ", track " << i;
      EXPECT_EQ(a.y, b.y);
      EXPECT_EQ(a.size(), kFrames);
      EXPECT_LE(a.x.capacity(), a.x.size() + a.x.size() / 8) << "long first rows: " << long_first;
    }
  }
}

TEST(TrajectoryReader, BuildsTheTracksAOneSampleAtATimeReferenceBuilds) {
  // 80 particles x 40 frames: batches of more than 1024 rows, so the parallel path runs.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const std::vector<Sample> samples = random_samples(seed, 80, 40);
    ReadOptions o;
    o.max_jump = seed <= 2 ? 10.0 : std::numeric_limits<double>::infinity();
    if (seed == 2) o.window = parse_window("-4:4,-100:100");
    const TrackSet want = reference_tracks(samples, o);
    for (int threads : {1, 3}) {
      o.threads = threads;
      expect_same_tracks(read(as_csv(samples), o), want);
    }
  }
}

TEST(TrajectoryReader, ReadsLargeDumpFramesInParallelWithTheSameResultAndMessages) {
  // Frames of 1500 atoms (parsed in parallel), rows in reverse order.
  auto dump = [](int frames, int bad_frame, int bad_row) {
    std::ostringstream s;
    s.precision(17);
    for (int k = 0; k < frames; ++k) {
      s << "ITEM: TIMESTEP\n"
        << k << "\nITEM: NUMBER OF ATOMS\n1500\n"
        << "ITEM: BOX BOUNDS ff ff pp\n-1e4 1e4\n-1e4 1e4\n-0.5 0.5\nITEM: ATOMS id type xu yu "
           "zu\n";
      for (int j = 0; j < 1500; ++j) {
        const int id = 1500 - j;
        s << id << " 1 " << (k == bad_frame && j == bad_row ? "x" : std::to_string(0.25 * k + id))
          << ' ' << -0.5 * k * id << " 0\n";
      }
    }
    return s.str();
  };
  ReadOptions one, many;
  one.threads = 1;
  many.threads = 4;
  const TrackSet a = read(dump(5, -1, 0), one), b = read(dump(5, -1, 0), many);
  ASSERT_EQ(a.tracks.size(), 1500u);
  expect_same_tracks(b, a);
  EXPECT_EQ(a.tracks[9].x[3], 0.75 + 10);
  EXPECT_EQ(a.tracks[9].y[2], -10.0);
  // Frame 3, row 1200: line 3 * 1509 + 9 + 1201.
  const std::string message = error_of(dump(5, 3, 1200), many);
  EXPECT_NE(message.find("test.dat:" + std::to_string(3 * 1509 + 9 + 1201) + ":"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("column 'x'"), std::string::npos) << message;
}

}  // namespace
}  // namespace anomdiff::stats
