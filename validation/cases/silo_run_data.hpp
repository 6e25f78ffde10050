// The files of one `anomdiff silo` run directory (docs/dem_output_format.md) that the claims of
// the seed paper about the silo (claims 6-14) are computed from, read into memory.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "dem/params.hpp"
#include "dem/velocity_field_plot.hpp"
#include "stats/trajectory.hpp"
#include "validation/cases/silo_tracks.hpp"

namespace anomdiff::validation {

// One row of flow_rate.csv.
struct FlowBin {
  double t_start = 0.0, t_end = 0.0;
  long discharged = 0;
};

struct RunData {
  std::filesystem::path dir;  // for messages
  stats::TrackSet tracks;     // trajectories.csv as read (no window, no splitting at jumps)
  std::vector<dem::VelocityFieldRow> field;  // velocity_field.csv, read by dem's reader
  std::vector<FlowBin> flow;
  bool has_exit_times = false;     // exits.csv present (newer runs, CONTRACTS 1a)
  std::vector<double> exit_times;  // since the opening [tau], in exit order
  double duration = 0.0;           // simulated time after the opening [tau] (summary.json)
  // summary.json "trajectory_window"; runs written before it existed wrote the window's grains
  // only: their window is every sample (an infinite box) and follow_time 0.
  WindowBox window;
  double follow_time = 0.0;  // [tau]
};

// What a run directory says of itself: an anomdiff run's summary.json, or a LAMMPS run's
// config.json (validation/cases/lammps_run_data.hpp).
struct RunInfo {
  double orifice = 0.0;  // [d]
  std::uint64_t seed = 0;
  long grains = 0;
  double duration = 0.0;  // discharge time [tau]
  bool lammps = false;    // made by LAMMPS from an `anomdiff silo --lammps-deck` deck
};
// True for a finished run of either engine: summary.json, or is_lammps_run.
[[nodiscard]] bool is_silo_run(const std::filesystem::path& dir);
// Throws std::invalid_argument naming the file for a missing or malformed one.
[[nodiscard]] RunInfo read_run_info(const std::filesystem::path& dir);
[[nodiscard]] dem::SiloConfig read_run_config(const std::filesystem::path& config_json);

// Either engine's run (is_lammps_run decides). Throws std::invalid_argument naming the file and
// line for a missing or malformed file.
[[nodiscard]] std::vector<FlowBin> read_flow_rate(const std::filesystem::path& csv);
[[nodiscard]] RunData read_run(const std::filesystem::path& dir);

}  // namespace anomdiff::validation
