// The velocity field averaged over independent runs (the seed paper's fig. 1: "20 independent
// simulations ... average them"). Each run's velocity_field.csv holds, per time window and cell,
// the mean v_y and its number of samples, so the average over runs is the sample-weighted mean
//   vy = sum_r vy_r n_r / sum_r n_r,   samples = sum_r n_r,
// i.e. exactly the mean over all grain samples of all runs in that cell and window.
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "dem/velocity_field_plot.hpp"

namespace anomdiff::dem {

// Combines the fields of several runs in the order given (the result does not depend on it
// beyond rounding; pass runs in seed order for byte-identical output). Runs may have grids of
// different heights (the grid follows each run's fill height): a cell missing from a run counts
// as 0 samples there. Throws std::invalid_argument when a window's [t_start, t_end) differs
// between runs (different sampling settings), naming the file; rows come out sorted by window,
// then y, then x, like the simulator's.
[[nodiscard]] std::vector<VelocityFieldRow> average_velocity_fields(
    std::span<const std::vector<VelocityFieldRow>> runs);

// Reads every file, averages, writes OUT_DIR/STEM.csv atomically and the heat map
// OUT_DIR/STEM.png (plot_velocity_field). Returns the averaged rows.
std::vector<VelocityFieldRow> write_velocity_field_average(
    std::span<const std::filesystem::path> csv_files,
    const std::filesystem::path& out_dir,
    const std::string& stem,
    const VelocityFieldPlot& plot);

}  // namespace anomdiff::dem
