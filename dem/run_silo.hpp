// A whole silo run with its output directory: config.json (the full effective configuration),
// the streamed outputs of dem/silo_outputs.hpp, flow_rate.csv, summary.json (deterministic:
// byte-identical for the same seed and settings) and timing.json (wall-clock figures, kept
// apart), velocity_field.png (gnuplot), and checkpoints (dem/checkpoint.hpp) written every
// checkpoint_every of simulated time and on SIGINT/SIGTERM.
#pragma once

#include <filesystem>

#include "dem/params.hpp"
#include "dem/silo_summary.hpp"

namespace anomdiff::dem {

struct RunSiloOptions {
  std::filesystem::path out_dir;
  bool resume = false;  // continue the run in out_dir from its last checkpoint
  // Non-empty: skip the preparation and open the outlet of this prepared pile (dem/pile.hpp);
  // the files are byte-identical to a run that prepared the pile itself. Refused (before
  // anything is written) when the pile's preparation settings differ from config's.
  std::filesystem::path from_pile;
};

struct RunSiloResult {
  bool completed = false;   // false: interrupted by a signal, a checkpoint was written
  int signal = 0;           // the signal that interrupted it
  double stopped_at = 0.0;  // the simulated time of that checkpoint [tau]
  SiloSummary summary;      // summary.json's content (deterministic); valid when completed
  SiloTiming timing;        // timing.json's content (wall clock)
};

// Throws std::invalid_argument for an empty out_dir (a run needs its own directory).
void validate(const RunSiloOptions& options);

// Throws std::invalid_argument for bad settings, for an out_dir that already holds a run (when
// not resuming) and for a resume whose settings differ from the checkpoint's.
RunSiloResult run_silo(const SiloConfig& config, const RunSiloOptions& options);

}  // namespace anomdiff::dem
