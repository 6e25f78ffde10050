// Checkpoints: the exact binary state of a silo run (simulation, output accumulators, output
// file lengths) plus the configuration it belongs to, framed by a magic string, a version and
// an FNV-1a checksum so that a torn or foreign file is rejected rather than misread.
// Files: <dir>/checkpoint.bin, the previous one kept as <dir>/checkpoint.prev.bin
// (core/atomic_file.hpp write_rotating).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dem/silo_outputs.hpp"
#include "dem/simulation.hpp"

namespace anomdiff::dem {

struct Checkpoint {
  std::string config_json;  // the run's effective configuration (config.json's content)
  SiloSimulation::State simulation;
  SiloOutputs::State outputs;
  // A prepared pile (dem/pile.hpp) only: the preparation's rows of kinetic_energy.csv.
  std::string energy_rows;
  double wall_seconds = 0.0;  // wall clock spent so far (only for timing.json)
  long discharge_wall_steps = 0;
  double discharge_wall_seconds = 0.0;
};

[[nodiscard]] std::string serialize(const Checkpoint& c);
// Returns nullopt for a file that is truncated, corrupted or of another version.
[[nodiscard]] std::optional<Checkpoint> deserialize(const std::string& bytes);

void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& c);
// One file; nullopt if it is missing, truncated, corrupted or of another version.
[[nodiscard]] std::optional<Checkpoint> read_checkpoint_file(const std::filesystem::path& file);
// The newest valid checkpoint in dir (checkpoint.bin, else checkpoint.prev.bin); throws
// std::invalid_argument naming the directory if there is none.
[[nodiscard]] Checkpoint read_checkpoint(const std::filesystem::path& dir);
// Every valid checkpoint in dir, newest first (checkpoint.bin, checkpoint.prev.bin), each with
// its file name; throws std::invalid_argument naming the directory if there is none.
[[nodiscard]] std::vector<std::pair<std::string, Checkpoint>> read_checkpoints(
    const std::filesystem::path& dir);

}  // namespace anomdiff::dem
