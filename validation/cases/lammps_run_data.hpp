// A silo run made by LAMMPS from a deck of `anomdiff silo --lammps-deck DIR` (dem/lammps_deck.hpp)
// and its run.sh, read into the RunData an anomdiff run gives (silo_run_data.hpp), so that
// `anomdiff validate --campaign` analyses campaigns made by either engine (docs/dem_lammps.md
// "Validating a LAMMPS-made campaign"). The deck's directory holds
//   config.json              the configuration (a run directory's, dem/config_json.hpp)
//   trajectories.lammpstrj   every mobile grain every sample_dt: id type x y vx vy radius mass,
//                            with ITEM: TIME in tau since the opening
//   exits.txt                "t count": the grains that left in the 80 steps before t
//   discharge.log            LAMMPS's log, whose last line says "discharge done: ..."
// and no summary.json. A run whose log does not say so has not finished and is not a run yet
// (as an anomdiff run without summary.json is not). What an anomdiff run writes is computed from
// these the way SiloOutputs computes it (dem/silo_outputs.cpp):
//   - the trajectory window: width x height centred at x = 0 and at window_centre_y, or, when
//     that is < 0, at the mean height of the grains at the opening (the dump's first frame);
//     follow_time from the configuration;
//   - the velocity field: the mean v_y of the grain samples per field_cell cell of
//     [-W/2, W/2] x [0, 1.2 fill_height + 2] per field_window, the opening's sample in window 0;
//   - the flow rate: exits per flow_bin, each chunk's count in the bin of its time (the exit
//     times are known to 80 steps, 0.01 tau by default: has_exit_times stays false);
//   - the tracks: the dump, read by stats' reader.
#pragma once

#include <filesystem>

#include "validation/cases/silo_run_data.hpp"

namespace anomdiff::validation {

// True when `dir` holds config.json, trajectories.lammpstrj, exits.txt and a discharge.log that
// says the discharge is done, but no summary.json.
[[nodiscard]] bool is_lammps_run(const std::filesystem::path& dir);

// Throws std::invalid_argument naming the file (and line) for a missing or malformed file, a
// dump that does not reach the configuration's discharge time (a truncated dump) or frames
// that are not sample_dt apart.
[[nodiscard]] RunData read_lammps_run(const std::filesystem::path& dir);

}  // namespace anomdiff::validation
