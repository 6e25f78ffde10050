// The streamed aging MSD (stats/streaming_msd.hpp) against what `fit` computes from the tracks
// it reads: the same lags, track counts, grid and read counts exactly; the MSD, the mean
// displacements and the drift within the rounding bound of two orders of summation (below).
#include "stats/streaming_msd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "stats/drift.hpp"
#include "stats/input_error.hpp"
#include "stats/synthetic_tracks.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats {
namespace {

constexpr double kUnit = std::numeric_limits<double>::epsilon() / 2;  // u

struct DumpShape {
  long particles = 90;
  long frames = 60;
  long id_stride = 1;    // ids 1, 1 + stride, ...: 10^7 sends them to the collector's hash map
  bool gaps = true;      // every 7th particle misses frames 20..24, every 11th frames 0..4
  bool jumps = false;    // every 13th particle jumps by 5 (in x) into frame 30
  bool shuffled = true;  // a frame's rows in an order of their own
};

// Brownian tracks with a drift (vx = 0.3, vy = -0.5 a unit of time), as a LAMMPS text dump of
// steps k (time k dt with ReadOptions::dt).
std::string dump(const DumpShape& shape) {
  const TrackSet set = brownian_tracks(shape.particles, shape.frames, 0.5, 0.1, 23);
  std::ostringstream out;
  out.precision(17);
  for (long k = 0; k < shape.frames; ++k) {
    std::ostringstream rows;
    rows.precision(17);
    long count = 0;
    for (long j = 0; j < shape.particles; ++j) {
      // A frame-dependent order: particle (j * 37 + k) mod N in row j.
      const long i = shape.shuffled ? (j * 37 + k) % shape.particles : j;
      const Track& t = set.tracks[static_cast<std::size_t>(i)];
      if (shape.gaps && t.id % 7 == 0 && k >= 20 && k < 25) continue;
      if (shape.gaps && t.id % 11 == 0 && k < 5) continue;
      const auto s = static_cast<std::size_t>(k);
      const double jump = shape.jumps && t.id % 13 == 0 && k >= 30 ? 5.0 : 0.0;
      rows << 1 + (t.id - 1) * shape.id_stride << ' ' << t.x[s] + 0.03 * k + jump << ' '
           << t.y[s] - 0.05 * k << " 0\n";
      ++count;
    }
    out << "ITEM: TIMESTEP\n"
        << k << "\nITEM: NUMBER OF ATOMS\n"
        << count << "\nITEM: BOX BOUNDS ff ff pp\n-100 100\n-100 100\n-0.5 0.5\n"
        << "ITEM: ATOMS id x y z\n"
        << rows.str();
  }
  return out.str();
}

// What `fit` analyses: the read's tracks, the global drift removed, the aging MSD.
struct ReadMsd {
  TrackSet tracks;
  ReadSummary summary;
  Velocity drift;
  MsdCurve axes[2];
  double position_bound = 0.0;  // P: max |x| + |v| t_max over the kept samples
  double drift_bound = 0.0;     // the bound on |v_streamed - v_read| per component
};

ReadMsd read_msd(const std::string& text, const ReadOptions& ro, const StreamingMsdOptions& so) {
  ReadMsd r;
  std::istringstream in(text);
  r.tracks = read_trajectories(in, "dump", ro, &r.summary);
  double max_abs = 0.0, end_to_end = 0.0, steps = 0.0;
  for (const Track& t : r.tracks.tracks) {
    for (Axis a : kAxes) {
      for (double v : t.component(a)) max_abs = std::max(max_abs, std::abs(v));
      end_to_end += std::abs(t.component(a).back() - t.component(a).front());
    }
    steps += static_cast<double>(t.size() - 1);
  }
  MsdOptions mo;
  mo.kind = MsdKind::kAging;
  mo.max_lag = so.max_lag;
  if (so.t_ref) {
    mo.reference_frame = std::lround((*so.t_ref - r.tracks.t0) / r.tracks.frame_dt);
  }
  if (so.remove_drift) {
    r.drift = mean_velocity(r.tracks);
    remove_global_drift(r.tracks, r.drift);
  }
  const double t_max = r.tracks.frame_dt * static_cast<double>(r.tracks.n_frames);
  r.position_bound = max_abs + std::hypot(r.drift.vx, r.drift.vy) * t_max;
  // Both sum the same tracks' end-to-end displacements (identical doubles) in two orders: each
  // sum within gamma_T of the sum of their magnitudes (Higham, Thm 4.4 ff.), then one division.
  const auto tracks = static_cast<double>(r.tracks.tracks.size());
  r.drift_bound = 2.0 * (tracks + 2.0) * kUnit * end_to_end / (steps * r.tracks.frame_dt);
  for (Axis a : kAxes) r.axes[static_cast<int>(a)] = compute_msd(r.tracks, a, mo);
  return r;
}

// One lag of n displacements. D bounds the magnitude of every displacement, shift and mean
// (|raw mean| + sqrt((n + 1) var): no sample lies further from the mean than sqrt(n var)) and of
// the drift's part c = v m dt. Each of the sums (the read's sum of (d - c)^2; the stream's
// sums of d - s and (d - s)^2) is within gamma_n ~ n u of the sum of its terms' magnitudes, each
// at most D^2 (or D); the read's displacements carry the rounding of its drift-corrected
// positions (4 u P each); the drift velocities differ by dv, i.e. c by dv m dt.
struct LagBound {
  double mean = 0.0, msd = 0.0;
};
LagBound lag_bound(const ReadMsd& r, int axis, std::size_t i) {
  const MsdCurve& c = r.axes[axis];
  const double n = c.pairs[i];
  const double v = axis == 0 ? r.drift.vx : r.drift.vy;
  const double flow = std::abs(v) * c.tau[i];
  const double var = std::max(0.0, c.msd[i] - c.mean_displacement[i] * c.mean_displacement[i]);
  const double d = std::abs(c.mean_displacement[i]) + 2.0 * flow + std::sqrt((n + 1.0) * var);
  const double gamma = 4.0 * (n + 2.0) * kUnit;
  const double dc = r.drift_bound * c.tau[i];
  const double p = 4.0 * kUnit * r.position_bound;
  return {gamma * d + p + dc, 2.0 * gamma * d * d + 2.0 * p * d + 2.0 * d * dc + dc * dc};
}

void expect_streamed_is_read(const std::string& text,
                             const ReadOptions& ro,
                             const StreamingMsdOptions& so) {
  const ReadMsd r = read_msd(text, ro, so);
  std::istringstream in(text);
  const StreamedAgingMsd s = stream_aging_msd(in, "dump", ro, so);
  EXPECT_EQ(s.t0, r.tracks.t0);
  EXPECT_EQ(s.frame_dt, r.tracks.frame_dt);
  EXPECT_EQ(s.n_frames, r.tracks.n_frames);
  EXPECT_EQ(s.reference_frame, r.axes[0].reference_frame);
  EXPECT_EQ(s.tracks, static_cast<long>(r.tracks.tracks.size()));
  EXPECT_EQ(s.read.samples_read, r.summary.samples_read);
  EXPECT_EQ(s.read.samples_kept, r.summary.samples_kept);
  EXPECT_EQ(s.read.particles, r.summary.particles);
  EXPECT_EQ(s.read.splits_at_gaps, r.summary.splits_at_gaps);
  EXPECT_EQ(s.read.splits_at_jumps, r.summary.splits_at_jumps);
  EXPECT_EQ(s.read.dropped_short_tracks, r.summary.dropped_short_tracks);
  EXPECT_NEAR(s.drift.vx, r.drift.vx, r.drift_bound);
  EXPECT_NEAR(s.drift.vy, r.drift.vy, r.drift_bound);
  for (int a = 0; a < 2; ++a) {
    const MsdCurve& got = s.axes[static_cast<std::size_t>(a)];
    const MsdCurve& want = r.axes[a];
    EXPECT_EQ(got.kind, MsdKind::kAging);
    EXPECT_EQ(got.lags, want.lags);
    EXPECT_EQ(got.tau, want.tau);
    EXPECT_EQ(got.pairs, want.pairs);
    ASSERT_EQ(got.msd.size(), want.msd.size());
    for (std::size_t i = 0; i < want.msd.size(); ++i) {
      const LagBound b = lag_bound(r, a, i);
      EXPECT_NEAR(got.msd[i], want.msd[i], b.msd) << "axis " << a << " lag " << want.lags[i];
      EXPECT_NEAR(got.mean_displacement[i], want.mean_displacement[i], b.mean)
          << "axis " << a << " lag " << want.lags[i];
    }
  }
}

ReadOptions dump_options() {
  ReadOptions ro;
  ro.dt = 0.1;
  ro.threads = 2;
  return ro;
}

TEST(StreamingMsd, IsTheReadTracksAgingMsdWithGapsAndShuffledRows) {
  expect_streamed_is_read(dump({}), dump_options(), {});
}

TEST(StreamingMsd, IsTheReadTracksAgingMsdFromALaterReferenceAndUpToAMaximumLag) {
  StreamingMsdOptions so;
  so.t_ref = 2.2;  // frame 22: inside the gaps of every 7th particle, which are then left out
  so.max_lag = 25;
  expect_streamed_is_read(dump({}), dump_options(), so);
  so.t_ref = 0.1;  // frame 1, the frame at which the grid becomes known
  expect_streamed_is_read(dump({}), dump_options(), so);
}

TEST(StreamingMsd, IsTheReadTracksAgingMsdWithoutDriftRemoval) {
  StreamingMsdOptions so;
  so.remove_drift = false;
  expect_streamed_is_read(dump({}), dump_options(), so);
}

TEST(StreamingMsd, SplitsAtJumpsAndWindowExitsAsTheReadDoes) {
  DumpShape shape;
  shape.jumps = true;
  ReadOptions ro = dump_options();
  ro.max_jump = 2.0;
  ro.window = Window{0.0, 50.0, -100.0, 200.0};  // tracks near x = 50 leave it and come back
  const std::string text = dump(shape);
  expect_streamed_is_read(text, ro, {});
  std::istringstream in(text);
  const StreamedAgingMsd s = stream_aging_msd(in, "dump", ro, {});
  EXPECT_GT(s.read.splits_at_jumps, 0);
  EXPECT_GT(s.read.splits_at_gaps, 0);
  EXPECT_LT(s.read.samples_kept, s.read.samples_read);
}

TEST(StreamingMsd, TakesLargeIdsAndTheRowsInFileOrder) {
  DumpShape shape;
  shape.id_stride = 10'000'000;  // beyond the collector's id table
  shape.shuffled = false;
  expect_streamed_is_read(dump(shape), dump_options(), {});
}

TEST(StreamingMsd, ReadsAFrameMajorCsv) {
  const TrackSet set = brownian_tracks(40, 30, 0.5, 0.25, 5);
  std::ostringstream csv;
  csv.precision(17);
  csv << "t,id,x,y\n";
  for (long k = 0; k < 30; ++k) {
    for (const Track& t : set.tracks) {
      const auto s = static_cast<std::size_t>(k);
      csv << 0.25 * static_cast<double>(k) << ',' << t.id << ',' << t.x[s] << ',' << t.y[s] << '\n';
    }
  }
  ReadOptions ro;
  ro.format = TrajectoryFormat::kCsv;
  expect_streamed_is_read(csv.str(), ro, {});
}

// A file whose rows are not in time order is refused at the first row that goes back in time.
TEST(StreamingMsd, RefusesRowsNotInTimeOrderNamingTheLine) {
  const std::string csv = "id,t,x,y\n1,0,0,0\n1,1,0.5,0\n2,0,1,1\n2,1,1.5,1\n";
  std::istringstream in(csv);
  try {
    static_cast<void>(stream_aging_msd(in, "tracks.csv", {}, {}));
    FAIL() << "no error";
  } catch (const RowsNotInTimeOrder& e) {  // its own type: a caller may read the tracks instead
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("time order"), std::string::npos) << e.what();
  }
}

TEST(StreamingMsd, RefusesATimeOffTheFirstTwoTimesGrid) {
  const std::string csv = "id,t,x,y\n1,0,0,0\n2,0,1,1\n1,1,0.5,0\n2,1,1.5,1\n1,2.5,1,0\n";
  std::istringstream in(csv);
  try {
    static_cast<void>(stream_aging_msd(in, "tracks.csv", {}, {}));
    FAIL() << "no error";
  } catch (const TrajectoryInputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("frame grid"), std::string::npos) << e.what();
  }
}

TEST(StreamingMsd, RefusesAReferenceTimeThatIsNoFrameTime) {
  const std::string text = dump({});
  for (double t_ref : {0.15, -0.1, 6.0}) {  // between frames, before the first, after the last
    StreamingMsdOptions so;
    so.t_ref = t_ref;
    std::istringstream in(text);
    EXPECT_THROW(static_cast<void>(stream_aging_msd(in, "dump", dump_options(), so)),
                 InvalidParameter)
        << t_ref;
  }
}

TEST(StreamingMsd, RefusesWhatTheReadRefuses) {
  const std::string one_frame = "id,t,x,y\n1,0,0,0\n2,0,1,1\n";
  std::istringstream in(one_frame);
  EXPECT_THROW(static_cast<void>(stream_aging_msd(in, "a.csv", {}, {})), TrajectoryInputError);
  const std::string one_particle = "id,t,x,y\n1,0,0,0\n1,1,1,1\n";
  std::istringstream in2(one_particle);
  EXPECT_THROW(static_cast<void>(stream_aging_msd(in2, "b.csv", {}, {})), TrajectoryInputError);
  ReadOptions one_axis;
  one_axis.one_axis = Axis::kX;
  std::istringstream in3(one_frame);
  EXPECT_THROW(static_cast<void>(stream_aging_msd(in3, "c.csv", one_axis, {})),
               std::invalid_argument);
  StreamingMsdOptions negative;
  negative.max_lag = -1;
  std::istringstream in4(one_frame);
  EXPECT_THROW(static_cast<void>(stream_aging_msd(in4, "d.csv", {}, negative)), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::stats
