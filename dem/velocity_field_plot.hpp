// The coarse-grained vertical velocity field (velocity_field.csv, docs/dem_output_format.md):
// its rows in memory, read back from a file, and drawn as a gnuplot heat map with one panel per
// chosen time window (the seed paper's fig. 1: the profile's evolution from the opening on).
// Shared by the run-average (dem/velocity_field_average.hpp) and anyone else who plots a field.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/gnuplot_runner.hpp"

namespace anomdiff::dem {

// One row of velocity_field.csv: the mean v_y of `samples` grain samples in the cell centred at
// (x, y) during [t_start, t_end) of window `window`.
struct VelocityFieldRow {
  long window = 0;
  double t_start = 0.0, t_end = 0.0;  // [tau] since the opening
  double x = 0.0, y = 0.0;            // cell centre [d]
  double vy = 0.0;                    // [d/tau]; 0 when samples == 0
  long samples = 0;
};

inline constexpr const char* kVelocityFieldHeader = "window,t_start,t_end,x,y,vy,samples";

// Throws std::invalid_argument naming FILE:LINE for a malformed row or header, and
// std::ios_base::failure when the file cannot be read.
[[nodiscard]] std::vector<VelocityFieldRow> read_velocity_field(const std::filesystem::path& csv);

// The CSV text (header + rows, %.10g like the simulator writes it).
[[nodiscard]] std::string velocity_field_csv(std::span<const VelocityFieldRow> rows);

// `panels` window indices spread evenly over [first, last] of the windows present, always
// including the first and the last (the developed regime); fewer when there are fewer windows.
[[nodiscard]] std::vector<long> evolution_windows(std::span<const VelocityFieldRow> rows,
                                                  int panels);

// Panels drawn when none are chosen: enough to show the opening, the transient and the
// developed regime side by side (the paper's fig. 1 has five to six stages per orifice).
inline constexpr int kDefaultFieldPanels = 6;

struct VelocityFieldPlot {
  std::string title = "coarse-grained v_y [d/tau]";
  std::vector<long> windows;  // windows to draw, left to right; empty: evolution_windows(6)
};

// Draws DIR/STEM.png through the shared gnuplot runner (core/gnuplot_runner.hpp), with its data
// DIR/STEM_plot.dat and script DIR/STEM.gp beside it. The palette diverges from white at rest
// (blue down, red up) over a colour range common to all panels and symmetric about 0, [-m, m]:
// m is the larger magnitude of the 2nd and 98th percentiles of v_y over the grain samples
// (cells weighted by their samples), so that the sparse, fast cells above the pile (reinserted
// grains falling in) saturate instead of washing out the profile in the pile; empty cells are
// blank. Not drawn (gnuplot missing or failing): no PNG, the data and script stay, and the
// result's error says why.
core::GnuplotResult plot_velocity_field(const std::filesystem::path& dir,
                                        const std::string& stem,
                                        std::span<const VelocityFieldRow> rows,
                                        const VelocityFieldPlot& plot);

}  // namespace anomdiff::dem
