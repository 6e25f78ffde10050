// Prepared piles (dem/run_silo.hpp prepare_pile): reading one back and checking that it was
// prepared with the same settings as the run that wants to start from it.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "dem/checkpoint.hpp"
#include "dem/params.hpp"

namespace anomdiff::dem {

// The settings the preparation depends on: config.json without the orifice, the discharge
// (time, reinsertion, exit depth) and the outputs other than energy_dt (the pile carries the
// preparation's kinetic_energy.csv rows).
[[nodiscard]] nlohmann::json preparation_settings(const SiloConfig& config);

// Reads the pile and checks it against config; throws std::invalid_argument naming the file
// and every differing setting ("--from-pile P: prepared with other settings: silo.grains
// (pile: 300, run: 200)"), or saying that the file is not a valid pile.
[[nodiscard]] Checkpoint read_pile(const std::filesystem::path& pile, const SiloConfig& config);

}  // namespace anomdiff::dem
