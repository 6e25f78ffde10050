// The aging MSD of a frame-major trajectory file in one streaming pass: no sample is kept, so
// memory is a few words per particle id, per distinct time and per lag, whatever the file's
// length (a 10^5-particle x 10^3-frame dump needs tens of MiB rather than the 1.6 GiB of its
// samples).
//
// The result is that of reading the tracks and analysing them as `anomdiff fit` does (the
// tracks of stats/trajectory_reader.hpp, the global drift of stats/drift.hpp removed, then
// compute_msd of the aging kind, stats/msd.hpp): the same lags and track counts exactly, the
// MSD and the means up to the order of the sums (rounding; the tests bound the difference).
// How, per sample of particle i at frame k, t_ref = frame r:
//   - i's current track continues when its last kept sample was at frame k - 1 and the step is
//     no jump longer than ReadOptions::max_jump; otherwise a new track starts at k (the read's
//     splits at gaps, window exits and jumps);
//   - at k = r the track's reference position is kept; at k > r a track that holds one adds
//     d = x_k - x_r to lag k - r: its count, and the sums of d - s and (d - s)^2, shifted by the
//     lag's first displacement s (the variance then needs no difference of large sums);
//   - a track that ends adds its end-to-end displacement and its steps to the drift's sums
//     (the one-frame displacements telescope: stats/drift.cpp).
// At the end, with c = v m dt the drift's displacement over lag m (0 without drift removal),
//   MSD(m) = M2(m)/n + (mean(m) - c)^2,  M2 = sum (d - s)^2 - (sum (d - s))^2 / n,
// which is sum (d - c)^2 / n.
//
// Frame-major means the rows come in time order (dumps, XYZ, H5MD; a CSV sorted by t): a time
// smaller than the one before it is refused, naming its line. The frame grid comes from the
// first two times and every later time must lie on it (t0 + k dt within 1e-6 of a frame, the
// read's tolerance); the reported dt is the smallest step between consecutive times, as the
// read's grid takes it.
#pragma once

#include <array>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>

#include "stats/drift.hpp"
#include "stats/input_error.hpp"
#include "stats/msd.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats {

// The refusal of a row whose time is before the previous row's: the file is not frame-major.
// A caller that can read the file again may read its tracks instead (`anomdiff msd` does).
class RowsNotInTimeOrder : public TrajectoryInputError {
 public:
  using TrajectoryInputError::TrajectoryInputError;
};

struct StreamingMsdOptions {
  std::optional<double> t_ref;  // a frame time; default: the first frame
  long max_lag = 0;             // in frames; 0: every lag the data have
  bool remove_drift = true;     // the global mean velocity, as `fit` removes it
};
// Throws InvalidParameter for a negative max_lag or a non-finite t_ref.
void validate(const StreamingMsdOptions& options);

struct StreamedAgingMsd {
  std::array<MsdCurve, 2> axes;  // x, y: kind aging, from reference_frame; drift removed if asked
  Velocity drift;                // the removed mean velocity (0 without drift removal)
  double t0 = 0.0;               // time of frame 0
  double frame_dt = 1.0;
  long n_frames = 0;  // frames on the grid, first to last time seen
  long reference_frame = 0;
  double t_ref = 0.0;  // time of reference_frame
  long tracks = 0;     // tracks of at least two frames, as a read would return them
  ReadSummary read;    // the read's counts, particles and splits included
};

// Throws TrajectoryInputError (file and line) for bad input and times off the grid,
// RowsNotInTimeOrder for rows not in time order; InvalidParameter for a t_ref that is not a frame
// time of the file and when no lag can be formed. ReadOptions::one_axis is refused
// (std::invalid_argument): both axes cost the same memory here.
[[nodiscard]] StreamedAgingMsd stream_aging_msd(const std::filesystem::path& path,
                                                const ReadOptions& read,
                                                const StreamingMsdOptions& options);
[[nodiscard]] StreamedAgingMsd stream_aging_msd(std::istream& in,
                                                const std::string& source,
                                                const ReadOptions& read,
                                                const StreamingMsdOptions& options);

}  // namespace anomdiff::stats
