// H5MD (https://www.nongnu.org/h5md/, HDF5): the trajectories of one particles group,
//   /particles/<group>/position/value  [frames][N][2 or 3]  (float or double)
//   /particles/<group>/position/time   [frames] (or step [frames] times --dt)
//   /particles/<group>/id/value        [frames][N] integers, optional (else slot k is id k + 1)
// The group is "all" if there is one, else the only group with a position. A slot whose id is
// negative or whose position is not finite holds no particle at that frame (how `anomdiff silo
// --h5md` and other writers mark grains outside the window). Read a frame at a time (a
// hyperslab each), so memory is bounded by the kept samples, as for the text formats. Every
// bad-input condition is a TrajectoryInputError "FILE:frame K: ..." (or "FILE: ..." for the
// layout); HDF5's own error printing is switched off while reading.
#pragma once

#include <filesystem>
#include <string>

#include "stats/trajectory.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats {

// True when the file starts with the HDF5 signature (\x89HDF\r\n\x1a\n).
[[nodiscard]] bool is_hdf5_file(const std::filesystem::path& path);

[[nodiscard]] TrackSet read_h5md(const std::filesystem::path& path,
                                 const ReadOptions& options,
                                 ReadSummary* summary = nullptr);

}  // namespace anomdiff::stats
