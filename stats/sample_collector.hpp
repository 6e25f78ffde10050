// Gathers the samples a reader parses, checks them, and turns them into a TrackSet.
// Internal to the readers (trajectory_reader.cpp, csv_reader.cpp, lammps_reader.cpp).
//
// Memory: the kept samples cost 16 bytes each (x and y as doubles; 8 with ReadOptions::one_axis),
// appended to the particle's own arrays, which finish() moves into its Track without a copy when
// the particle is one uninterrupted track, plus a few words per particle and per distinct time.
// Times are not stored per sample: a particle's times are kept as runs of equal steps (one run for
// a regularly sampled particle), from which finish() recovers every sample's frame. Lookups: the id
// is an index into a table when ids are small non-negative integers (the usual 1..N), a hash lookup
// otherwise; the set of distinct times is looked up only when the time changes from one sample
// to the next (once per frame in frame-major files).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "stats/trajectory.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats::detail {

// Where a streaming analysis (stats/streaming_msd.hpp) takes the samples instead of the
// collector keeping them: every change of the time from one sample to the next (outside the
// window or not: the frame grid is that of every time in the file), then each kept sample at
// that time, with the particle's slot (0, 1, ... in order of first appearance).
class SampleStream {
 public:
  virtual void time(double t, long line) = 0;
  virtual void take(std::uint32_t slot, double x, double y, long line) = 0;

 protected:
  ~SampleStream() = default;
};

class SampleCollector {
 public:
  SampleCollector(std::string source, const ReadOptions& options);

  // One sample from `line`. Throws TrajectoryInputError for a duplicated (id, t) or a time
  // before the id's previous one. Samples outside the window are counted, not kept.
  void add(long id, double t, double x, double y, long line);

  // A hint from the reader: about this many samples per particle are expected (e.g. the frames
  // of a dump, estimated from the file size). Arrays are then sized once instead of grown.
  void expect_samples_per_particle(std::size_t n) noexcept { expected_per_particle_ = n; }

  // From now on the samples go to `stream` (after the same checks, scaling and window), and
  // nothing is kept: call finish_stream() at the end instead of finish().
  void stream_to(SampleStream* stream) noexcept { stream_ = stream; }
  // The whole-file checks of finish() that do not need the samples (no rows, an empty window);
  // fills the summary's sample counts.
  void finish_stream(ReadSummary& summary, long last_line) const;

  // Builds the tracks: puts the times on a uniform grid (throws if they are not on one), splits
  // each particle at gaps and at jumps > max_jump, and refuses data that cannot give an MSD
  // (no rows, a single frame, an empty window, a single particle). `last_line` is used in the
  // messages of whole-file conditions.
  [[nodiscard]] TrackSet finish(ReadSummary& summary, long last_line);

 private:
  // Kept samples [begin, next run's begin) have times t_begin + j step (j = 0, 1, ...), each
  // within a relative 1e-9 of the step before it; step_in is the step into sample `begin`
  // from the particle's previous kept sample (0 for the first).
  struct Run {
    std::size_t begin = 0;
    double t_begin = 0.0;
    double step = 0.0;  // 0 while the run has a single sample
    double step_in = 0.0;
  };
  struct Particle {
    long id = 0;
    double last_t = 0.0;  // of the last sample read, kept or not
    long last_line = 0;
    bool seen = false;
    double last_kept_t = 0.0;
    std::vector<double> x, y;  // kept samples, in time order (one stays empty: one_axis)
    std::vector<Run> runs;
    [[nodiscard]] std::size_t samples() const noexcept { return x.empty() ? y.size() : x.size(); }
    [[nodiscard]] std::size_t capacity() const noexcept {
      return x.empty() ? y.capacity() : x.capacity();
    }
  };
  // Whether the coordinate is kept (both, unless ReadOptions::one_axis names the other).
  [[nodiscard]] bool keeps(Axis a) const noexcept {
    return !options_.one_axis || *options_.one_axis == a;
  }

  Particle& particle(long id);
  void keep(Particle& p, double t, double x, double y);

  // The pieces of finish(): the frame grid of every distinct time (or why there is none), the
  // slots of the particles with samples in id order, where a particle's tracks start (at sample
  // 0, at every gap and every jump), and its tracks appended to `set`.
  struct FrameGrid {
    double t0 = 0.0, spacing = 0.0;
    long n_frames = 0;
  };
  [[nodiscard]] FrameGrid frame_grid() const;
  [[nodiscard]] std::vector<std::pair<long, std::uint32_t>> particles_in_id_order() const;
  void track_starts(const Particle& p,
                    double spacing,
                    ReadSummary& summary,
                    std::vector<std::size_t>& starts) const;
  static void append_tracks(Particle& p,
                            const std::vector<std::size_t>& starts,
                            const FrameGrid& grid,
                            ReadSummary& summary,
                            TrackSet& set);

  std::string source_;
  ReadOptions options_;
  std::vector<Particle> particles_;
  std::vector<std::uint32_t> dense_slot_;  // id -> slot + 1 (0: none), for small ids
  std::unordered_map<long, std::uint32_t> sparse_slot_;
  std::unordered_map<double, long> first_line_of_time_;  // every distinct time, kept or not
  double last_time_ = 0.0;
  bool any_time_ = false;
  std::size_t expected_per_particle_ = 0;
  SampleStream* stream_ = nullptr;
  long samples_read_ = 0;
  long samples_kept_ = 0;
};

}  // namespace anomdiff::stats::detail
