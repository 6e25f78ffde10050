// How run_silo (dem/run_silo.hpp) enters its output directory: a fresh run claims it and writes
// the first checkpoint (after which it is resumable), optionally opening a prepared pile; a
// resume restores the newest checkpoint whose streams are intact; a finished run is reported,
// not rerun.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "dem/checkpoint.hpp"
#include "dem/run_silo.hpp"

namespace anomdiff::dem {

// The summary and timing of a run that has finished (summary.json exists), after checking its
// settings against config; nullopt when the run has not finished.
[[nodiscard]] std::optional<RunSiloResult> finished_run(const std::filesystem::path& dir,
                                                        const SiloConfig& config);

// Claims dir (config.json, created exclusively), starts the streams, opens from_pile when
// given, and writes the first checkpoint. A failure before that checkpoint removes what was
// written, so that the directory can be used again.
[[nodiscard]] Checkpoint start_fresh_run(const std::filesystem::path& dir,
                                         const std::string& config_text,
                                         const std::filesystem::path& from_pile,
                                         const SiloConfig& config,
                                         SiloSimulation& sim,
                                         SiloOutputs& outputs);

// Restores sim and outputs from the newest checkpoint of dir whose streams match it; throws
// std::invalid_argument naming every setting that differs from config_text's.
[[nodiscard]] Checkpoint resume_run(const std::filesystem::path& dir,
                                    const std::string& config_text,
                                    const SiloConfig& config,
                                    SiloSimulation& sim,
                                    SiloOutputs& outputs);

}  // namespace anomdiff::dem
