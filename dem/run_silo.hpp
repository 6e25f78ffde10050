// A whole silo run with its output directory: config.json (the full effective configuration),
// the streamed outputs of dem/silo_outputs.hpp, flow_rate.csv, summary.json (deterministic:
// byte-identical for the same seed and settings) and timing.json (wall-clock figures, kept
// apart), velocity_field.png (gnuplot), and checkpoints (dem/checkpoint.hpp) written every
// checkpoint_every of simulated time and on SIGINT/SIGTERM.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "dem/params.hpp"

namespace anomdiff::dem {

struct RunSiloOptions {
  std::filesystem::path out_dir;
  bool resume = false;  // continue the run in out_dir from its last checkpoint
  // Non-empty: skip the preparation and open the outlet of this prepared pile (prepare_pile);
  // the files are byte-identical to a run that prepared the pile itself. Refused (before
  // anything is written) when the pile's preparation settings differ from config's.
  std::filesystem::path from_pile;
};

struct RunSiloResult {
  bool completed = false;  // false: interrupted by a signal, a checkpoint was written
  nlohmann::json summary;  // summary.json's content (deterministic)
  nlohmann::json timing;   // timing.json's content (wall clock)
};

// Throws std::invalid_argument for bad settings, for an out_dir that already holds a run (when
// not resuming) and for a resume whose settings differ from the checkpoint's.
RunSiloResult run_silo(const SiloConfig& config, const RunSiloOptions& options);

// Fills and settles (outlet closed) as run_silo would and writes the state at the moment the
// outlet would open, atomically, to `pile` (the checkpoint format, dem/checkpoint.hpp, with
// the preparation's kinetic_energy.csv rows). The preparation does not depend on the orifice,
// so one pile serves every orifice of a seed. Returns {"preparation_time", "settled",
// "ke_per_grain_at_opening", "grains", "seed", "width", "steps", "wall_seconds"}.
// Throws std::invalid_argument for bad settings or protocol.open_outlet = false.
nlohmann::json prepare_pile(const SiloConfig& config, const std::filesystem::path& pile);

// Flow rate over [t0, t1] from the exit times, with a batch-means standard error over
// `blocks` equal sub-intervals.
struct FlowRate {
  double rate = 0.0, error = 0.0;
  long count = 0;
};
[[nodiscard]] FlowRate flow_rate(const std::vector<double>& exit_times,
                                 double t0,
                                 double t1,
                                 int blocks = 8);

}  // namespace anomdiff::dem
