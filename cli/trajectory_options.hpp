// The options of the commands that read trajectories (fit, msd): the file, how it is read
// (format, times, units, window, splits) and the MSD's reference and drift, registered once so
// that both commands spell and check them alike.
#pragma once

#include "cli/fit_report.hpp"

namespace CLI {
class App;
}

namespace anomdiff::cli {

// FILE, --format, --dt, --fps, --mpp, --window, --t-ref, --max-jump, --strict, --no-drift and
// --threads into `args` (fit_settings() turns them into the read's options).
void add_trajectory_options(CLI::App& cmd, FitArgs& args);

}  // namespace anomdiff::cli
