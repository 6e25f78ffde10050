// Gathers the samples a reader parses, checks them, and turns them into a TrackSet.
// Internal to the readers (trajectory_reader.cpp, csv_reader.cpp, lammps_reader.cpp).
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "stats/trajectory.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats::detail {

class SampleCollector {
 public:
  SampleCollector(std::string source, const ReadOptions& options);

  // One sample from `line`. Throws TrajectoryInputError for a duplicated (id, t) or a time
  // before the id's previous one. Samples outside the window are counted, not kept.
  void add(long id, double t, double x, double y, long line);

  // Builds the tracks: puts the times on a uniform grid (throws if they are not on one), splits
  // each particle at gaps and at jumps > max_jump, and refuses data that cannot give an MSD
  // (no rows, a single frame, an empty window, a single particle). `last_line` is used in the
  // messages of whole-file conditions.
  [[nodiscard]] TrackSet finish(ReadSummary& summary, long last_line);

 private:
  struct Particle {
    double last_t = 0.0;
    long last_line = 0;
    std::vector<double> t, x, y;  // kept samples, in time order
  };

  std::string source_;
  ReadOptions options_;
  std::unordered_map<long, Particle> particles_;
  std::unordered_map<double, long> first_line_of_time_;  // every distinct time, kept or not
  long samples_read_ = 0;
  long samples_kept_ = 0;
};

}  // namespace anomdiff::stats::detail
