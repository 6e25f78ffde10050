// Readers for particle trajectories (formats specified in docs/trajectory_formats.md):
//   csv      our CSV, header naming id,t,x,y[,z] in any order;
//   trackpy  trackpy's CSV: frame, particle, x, y, any other columns ignored, a leading
//            (unnamed) pandas index column tolerated; time = frame * dt;
//   lammps   LAMMPS/LIGGGHTS text dumps (ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS, also
//            triclinic / optional TIME / ATOMS with any column order); positions from xu yu if
//            present, else x y (+ image flags ix iy when present), else scaled xsu ysu / xs ys
//            converted with the box; time = TIME if present, else step * dt;
//   xyz      extended XYZ (ASE, OVITO) and plain XYZ (stats/xyz_reader.cpp): Properties= names
//            the columns, pos the positions, id the ids (else the row); Time= or step * dt;
//   h5md     H5MD (HDF5): particles/<group>/position (value, step, time), read a frame at a
//            time (stats/h5md_reader.hpp); only from a file path, not a stream.
// A path "-" is standard input; gzip data is decompressed on the fly (stats/input_source.hpp).
//
// The file is streamed in blocks of lines, parsed in parallel and taken in file order; memory
// is bounded by the kept samples (16 bytes each: x and y; see stats/sample_collector.hpp), plus
// a few words per particle id and per frame, never by the file size. Every bad-input condition
// throws TrajectoryInputError naming file and line; recoverable oddities go to
// ReadSummary::warnings.
#pragma once

#include <filesystem>
#include <istream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stats/input_error.hpp"
#include "stats/trajectory.hpp"

namespace anomdiff::stats {

enum class TrajectoryFormat { kAuto, kCsv, kTrackpy, kLammps, kXyz, kH5md };

// "auto", "csv", "trackpy", "lammps", "xyz", "h5md"; throws std::invalid_argument otherwise.
[[nodiscard]] TrajectoryFormat parse_format_name(std::string_view name);
[[nodiscard]] const char* format_name(TrajectoryFormat format) noexcept;

// A rectangular region [x0, x1] x [y0, y1]; samples outside are dropped (which splits a track
// that leaves and re-enters).
struct Window {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  [[nodiscard]] bool contains(double x, double y) const noexcept {
    return x >= x0 && x <= x1 && y >= y0 && y <= y1;
  }
};
// "x0:x1,y0:y1"; throws std::invalid_argument naming the text.
[[nodiscard]] Window parse_window(std::string_view text);

struct ReadOptions {
  TrajectoryFormat format = TrajectoryFormat::kAuto;
  double dt = 1.0;  // time per frame (trackpy) or per step (dumps without ITEM: TIME)
  std::optional<Window> window;
  double max_jump = std::numeric_limits<double>::infinity();  // split tracks at longer steps
  // --mpp: every position is multiplied by this (microns per pixel, as trackpy's emsd takes
  // it); the window and max_jump are in the scaled units.
  double length_scale = 1.0;
  bool strict = false;  // a truncated last frame is an error rather than a warning
  int threads = 0;      // for parsing rows (0: all cores); the result does not depend on it
  // Keep only this coordinate (the other's arrays stay empty): half the memory, for a caller
  // that analyses one axis at a time (stats/fit_analysis.hpp reads a large file once per axis).
  // The tracks are those of a read of both: every split but the jumps' needs one coordinate
  // alone, so it cannot be combined with a finite max_jump.
  std::optional<Axis> one_axis;
};
// Throws InvalidParameter for dt <= 0 or non-finite, length_scale <= 0 or non-finite, max_jump
// <= 0 or NaN, an empty window, one_axis with a finite max_jump.
void validate(const ReadOptions& options);

struct ReadSummary {
  TrajectoryFormat format = TrajectoryFormat::kAuto;  // the format actually read
  long lines = 0;
  long samples_read = 0;  // data rows/atoms parsed
  long samples_kept = 0;  // inside the window
  long particles = 0;     // distinct ids kept
  long splits_at_gaps = 0;
  long splits_at_jumps = 0;
  long dropped_short_tracks = 0;  // runs of a single frame, useless for displacements
  std::vector<std::string> warnings;
};

// Detects the format of a first non-empty line (kAuto when none fits).
[[nodiscard]] TrajectoryFormat detect_format(std::string_view first_line);

[[nodiscard]] TrackSet read_trajectories(std::istream& in,
                                         const std::string& source,
                                         const ReadOptions& options,
                                         ReadSummary* summary = nullptr);
// Opens the file (std::ios_base::failure naming it if it cannot be opened) and reads it.
[[nodiscard]] TrackSet read_trajectories(const std::filesystem::path& path,
                                         const ReadOptions& options,
                                         ReadSummary* summary = nullptr);

}  // namespace anomdiff::stats
