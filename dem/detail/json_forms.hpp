// dem's JSON objects, inside dem (this folder is not installed): the full effective
// configuration (config.json, written into every output directory and read back by --resume,
// which must continue with exactly the same settings), the run's summary.json and timing.json, a
// pile's report, and the settings a pile is checked against. Everything outside dem sees these
// files as text (dem/config_json.hpp): no public dem header names a JSON type.
#pragma once

#include <nlohmann/json.hpp>

#include "dem/params.hpp"
#include "dem/silo_summary.hpp"

namespace anomdiff::dem {

[[nodiscard]] nlohmann::json to_json(const SiloConfig& c);
// Throws std::invalid_argument naming the missing or mistyped key.
[[nodiscard]] SiloConfig config_from_json(const nlohmann::json& j);

// The settings that determine a run's results: config.json without the checkpoint interval
// (a resumed or checkpointed run is byte-identical to a plain one).
[[nodiscard]] nlohmann::json summary_settings(const SiloConfig& config);
// The settings a preparation depends on: config.json without the orifice, the discharge
// (time, reinsertion, exit depth) and the outputs other than energy_dt (the pile carries the
// preparation's kinetic_energy.csv rows).
[[nodiscard]] nlohmann::json preparation_settings(const SiloConfig& config);

// summary.json. Read back, every field but `settings` is restored (the caller compares the
// settings with its own configuration and keeps that); throws nlohmann::json::exception for a
// missing or mistyped key.
[[nodiscard]] nlohmann::json to_json(const SiloSummary& s);
[[nodiscard]] SiloSummary silo_summary_from_json(const nlohmann::json& j);
// timing.json.
[[nodiscard]] nlohmann::json to_json(const SiloTiming& t);
[[nodiscard]] SiloTiming silo_timing_from_json(const nlohmann::json& j);
[[nodiscard]] nlohmann::json to_json(const PileSummary& p);

}  // namespace anomdiff::dem
