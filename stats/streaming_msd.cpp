#include "stats/streaming_msd.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "stats/input_error.hpp"
#include "stats/input_source.hpp"
#include "stats/trajectory_stream.hpp"

namespace anomdiff::stats {

namespace {

constexpr long kNone = -1;
constexpr double kGridTolerance = 1e-6;  // of a frame, as the read's grid

// One lag's displacements d, shifted by the first one (s) so that the variance is a sum of
// small squares rather than a difference of large sums.
struct LagSums {
  double n = 0.0;
  double shift_x = 0.0, shift_y = 0.0;
  double sum_x = 0.0, sum_y = 0.0;    // sum (d - s)
  double sum_xx = 0.0, sum_yy = 0.0;  // sum (d - s)^2
};

// A particle's current track.
struct OpenTrack {
  long last_frame = kNone;  // of its last kept sample; kNone: none yet
  double last_x = 0.0, last_y = 0.0;
  long first_frame = 0;
  double first_x = 0.0, first_y = 0.0;
  long ref_frame = kNone;  // the frame of ref_x/ref_y: the reference frame once reached
  double ref_x = 0.0, ref_y = 0.0;
};

class AgingAccumulator final : public detail::SampleStream {
 public:
  AgingAccumulator(std::string source, const ReadOptions& read, const StreamingMsdOptions& options)
      : source_(std::move(source)),
        options_(options),
        max_jump_sq_(read.max_jump * read.max_jump),
        check_jumps_(std::isfinite(read.max_jump)) {}

  void time(double t, long line) override {
    if (!any_time_) {
      any_time_ = true;
      t0_ = t_ = t;
      return;
    }
    if (t < t_) {
      throw RowsNotInTimeOrder(
          source_, line,
          "t = " + format_double(t) + " after t = " + format_double(t_) +
              ": the streamed aging MSD needs the rows in time order (frame-major, as dumps are)");
    }
    min_step_ = std::min(min_step_, t - t_);
    if (spacing_ == 0.0) {
      spacing_ = t - t0_;
      resolve_reference();
    }
    const double k = (t - t0_) / spacing_;
    if (std::abs(k - std::round(k)) > kGridTolerance) {
      throw TrajectoryInputError(source_, line,
                                 "t = " + format_double(t) +
                                     " is not on the frame grid t0 + k dt of the first two times "
                                     "(t0 = " +
                                     format_double(t0_) + ", dt = " + format_double(spacing_) +
                                     "): the MSD needs a uniform sampling interval");
    }
    frame_ = std::lround(k);
    t_ = t;
  }

  void take(std::uint32_t slot, double x, double y, long /*line*/) override {
    if (slot >= particles_.size()) particles_.resize(static_cast<std::size_t>(slot) + 1);
    OpenTrack& p = particles_[slot];
    const long k = frame_;
    if (p.last_frame == kNone) {
      start_track(p, k, x, y);
    } else if (k != p.last_frame + 1) {
      ++read_.splits_at_gaps;
      close_track(p);
      start_track(p, k, x, y);
    } else if (check_jumps_ && is_jump(p, x, y)) {
      ++read_.splits_at_jumps;
      close_track(p);
      start_track(p, k, x, y);
    }
    if (k == reference_) {
      p.ref_frame = k;
      p.ref_x = x;
      p.ref_y = y;
    } else if (reference_ != kNone && p.ref_frame == reference_ && k > reference_) {
      add(k - reference_, x - p.ref_x, y - p.ref_y);
    }
    p.last_frame = k;
    p.last_x = x;
    p.last_y = y;
  }

  [[nodiscard]] StreamedAgingMsd finish(const ReadSummary& counts) {
    StreamedAgingMsd r;
    read_.format = counts.format;
    read_.lines = counts.lines;
    read_.samples_read = counts.samples_read;
    read_.samples_kept = counts.samples_kept;
    read_.warnings = counts.warnings;
    for (OpenTrack& p : particles_) {
      if (p.last_frame == kNone) continue;
      ++read_.particles;
      close_track(p);
    }
    particles_ = {};
    check_whole_file(counts.lines);
    r.t0 = t0_;
    r.frame_dt = min_step_;
    r.n_frames = std::lround((t_ - t0_) / min_step_) + 1;
    r.reference_frame = reference_;
    r.t_ref = t0_ + min_step_ * static_cast<double>(reference_);
    r.tracks = tracks_;
    if (options_.remove_drift) {
      const double time = steps_ * min_step_;
      r.drift = {drift_x_ / time, drift_y_ / time};
    }
    for (Axis a : kAxes) r.axes[static_cast<std::size_t>(a)] = curve(a, r.drift, min_step_);
    r.read = std::move(read_);
    return r;
  }

 private:
  void resolve_reference() {
    if (!options_.t_ref) {
      reference_ = 0;
      return;
    }
    const double k = (*options_.t_ref - t0_) / spacing_;
    if (k < -kGridTolerance || std::abs(k - std::round(k)) > kGridTolerance) {
      throw InvalidParameter("stream_aging_msd", "StreamingMsdOptions.t_ref", *options_.t_ref,
                             "must be a frame time t0 + k dt (t0 = " + format_double(t0_) +
                                 ", dt = " + format_double(spacing_) + ", k >= 0)");
    }
    reference_ = std::lround(k);
  }

  [[nodiscard]] bool is_jump(const OpenTrack& p, double x, double y) const {
    const double dx = x - p.last_x, dy = y - p.last_y;
    return dx * dx + dy * dy > max_jump_sq_;
  }

  static void start_track(OpenTrack& p, long k, double x, double y) {
    p.first_frame = k;
    p.first_x = x;
    p.first_y = y;
    p.ref_frame = k;
    p.ref_x = x;
    p.ref_y = y;
  }

  void close_track(const OpenTrack& p) {
    const long steps = p.last_frame - p.first_frame;
    if (steps < 1) {
      ++read_.dropped_short_tracks;
      return;
    }
    ++tracks_;
    drift_x_ += p.last_x - p.first_x;
    drift_y_ += p.last_y - p.first_y;
    steps_ += static_cast<double>(steps);
  }

  void add(long lag, double dx, double dy) {
    if (options_.max_lag > 0 && lag > options_.max_lag) return;
    const auto m = static_cast<std::size_t>(lag);
    if (m >= lags_.size()) lags_.resize(m + 1);
    LagSums& s = lags_[m];
    if (s.n == 0.0) {
      s.shift_x = dx;
      s.shift_y = dy;
    }
    const double ex = dx - s.shift_x, ey = dy - s.shift_y;
    s.n += 1.0;
    s.sum_x += ex;
    s.sum_y += ey;
    s.sum_xx += ex * ex;
    s.sum_yy += ey * ey;
  }

  // The read's whole-file conditions that the collector cannot check without the samples.
  void check_whole_file(long last_line) const {
    if (spacing_ == 0.0) {
      throw TrajectoryInputError(
          source_, last_line,
          "a single frame (t = " + format_double(t0_) + "): displacements need at least two");
    }
    if (read_.particles < 2) {
      throw TrajectoryInputError(source_, last_line,
                                 "a single particle: the ensemble averages need at least two");
    }
    if (tracks_ < 2) {
      throw TrajectoryInputError(source_, last_line,
                                 "fewer than two tracks of at least two consecutive frames");
    }
    if (options_.t_ref && *options_.t_ref > t_ + kGridTolerance * spacing_) {
      throw InvalidParameter("stream_aging_msd", "StreamingMsdOptions.t_ref", *options_.t_ref,
                             "must be a frame time in [" + format_double(t0_) + ", " +
                                 format_double(t_) + "] (dt = " + format_double(min_step_) + ")");
    }
    if (lags_.size() < 2) {
      throw InvalidParameter("stream_aging_msd", "t_ref (frame)", static_cast<double>(reference_),
                             "no track is present at t_ref and at a later frame");
    }
  }

  [[nodiscard]] MsdCurve curve(Axis axis, Velocity drift, double dt) const {
    const bool x = axis == Axis::kX;
    const double v = x ? drift.vx : drift.vy;
    MsdCurve c;
    c.kind = MsdKind::kAging;
    c.axis = axis;
    c.reference_frame = reference_;
    for (std::size_t m = 1; m < lags_.size(); ++m) {
      const LagSums& s = lags_[m];
      if (s.n == 0.0) continue;
      const double sum = x ? s.sum_x : s.sum_y, squares = x ? s.sum_xx : s.sum_yy;
      const double mean = (x ? s.shift_x : s.shift_y) + sum / s.n;
      const double m2 = std::max(0.0, squares - sum * sum / s.n);
      const double flow = v * (dt * static_cast<double>(m));
      c.lags.push_back(static_cast<long>(m));
      c.tau.push_back(static_cast<double>(m) * dt);
      c.msd.push_back(m2 / s.n + (mean - flow) * (mean - flow));
      c.pairs.push_back(s.n);
      c.mean_displacement.push_back(mean - flow);
    }
    return c;
  }

  std::string source_;
  StreamingMsdOptions options_;
  double max_jump_sq_;
  bool check_jumps_;
  // The frame grid: t0 + k spacing, spacing from the first two times.
  bool any_time_ = false;
  double t0_ = 0.0, t_ = 0.0, spacing_ = 0.0;
  double min_step_ = std::numeric_limits<double>::infinity();
  long frame_ = 0;
  long reference_ = kNone;            // known from the second time on
  std::vector<OpenTrack> particles_;  // by the collector's slot
  std::vector<LagSums> lags_;         // by lag
  // The drift: the finished tracks' end-to-end displacements and steps.
  double drift_x_ = 0.0, drift_y_ = 0.0, steps_ = 0.0;
  long tracks_ = 0;
  ReadSummary read_;  // the stream's counts (particles, splits, dropped tracks)
};

void check_options(const ReadOptions& read, const StreamingMsdOptions& options) {
  validate(read);
  validate(options);
  if (read.one_axis) {
    throw std::invalid_argument(
        "stream_aging_msd: ReadOptions.one_axis is not for a streamed MSD (no sample is kept)");
  }
}

}  // namespace

void validate(const StreamingMsdOptions& options) {
  if (options.max_lag < 0) {
    throw InvalidParameter("StreamingMsdOptions", "max_lag", static_cast<double>(options.max_lag),
                           "must be >= 0 (0: every lag the data have)");
  }
  if (options.t_ref && !std::isfinite(*options.t_ref)) {
    throw InvalidParameter("StreamingMsdOptions", "t_ref", *options.t_ref, "must be finite");
  }
}

StreamedAgingMsd stream_aging_msd(const std::filesystem::path& path,
                                  const ReadOptions& read,
                                  const StreamingMsdOptions& options) {
  check_options(read, options);
  AgingAccumulator accumulator(is_standard_input(path) ? kStandardInputName : path.string(), read,
                               options);
  ReadSummary counts;
  detail::stream_trajectories(path, read, accumulator, counts);
  return accumulator.finish(counts);
}

StreamedAgingMsd stream_aging_msd(std::istream& in,
                                  const std::string& source,
                                  const ReadOptions& read,
                                  const StreamingMsdOptions& options) {
  check_options(read, options);
  AgingAccumulator accumulator(source, read, options);
  ReadSummary counts;
  detail::stream_trajectories(in, source, read, accumulator, counts);
  return accumulator.finish(counts);
}

}  // namespace anomdiff::stats
