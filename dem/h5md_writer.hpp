// `anomdiff silo --h5md`: trajectories.csv (id,t,x,y, docs/dem_output_format.md) as H5MD 1.1
// (HDF5), for OVITO, MDAnalysis and other H5MD readers:
//   /h5md                      version = [1, 1], author and creator groups (anomdiff VERSION)
//   /particles/trajectory/box       dimension = 3, boundary = ["none", "none", "none"]
//   /particles/trajectory           reduced_units = "length d = 1 ..., time tau = sqrt(d/g)"
//   /particles/trajectory/position  value [frames][N][3] (d; z = 0: the silo is 2D),
//                                   step [frames], time [frames] (tau); N = every grain id that
//                                   appears, one slot each
//   /particles/trajectory/id        value [frames][N]: the grain's id, -1 where absent
// No `unit` attributes (reduced units are dimensionless; MDAnalysis refuses unit strings it does
// not know). The group's name and the third dimension are what MDAnalysis 2.4 needs to open the
// file without a topology (docs/dem_output_format.md gives the two lines).
// A grain absent from a frame (outside the window) has NaN as position and -1 as id, the
// convention stats/h5md_reader.hpp reads: `anomdiff fit` on the .h5md gives what it gives on
// the CSV. Frames are written one at a time (chunked, deflate-compressed: the absent slots
// cost little), so memory is O(N + frames). The file appears whole or not at all (written
// beside and renamed).
#pragma once

#include <filesystem>
#include <string>

namespace anomdiff::dem {

struct H5mdWriteSummary {
  long frames = 0;
  long slots = 0;    // distinct grain ids
  long samples = 0;  // rows of the CSV
};

// Throws std::invalid_argument naming csv:line for a row it cannot read, std::ios_base::failure
// when a file cannot be read or written. `sample_dt` gives the H5MD step of each frame.
H5mdWriteSummary write_h5md_trajectories(const std::filesystem::path& csv,
                                         const std::filesystem::path& h5md,
                                         double sample_dt,
                                         const std::string& creator_version);

}  // namespace anomdiff::dem
