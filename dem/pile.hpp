// Prepared piles: the state of a silo at the moment its outlet would open, written once per seed
// and opened by every orifice's run (dem/run_silo.hpp RunSiloOptions::from_pile); reading one
// back checks that it was prepared with the same settings as the run that wants to start from it.
#pragma once

#include <filesystem>

#include "dem/checkpoint.hpp"
#include "dem/params.hpp"
#include "dem/silo_summary.hpp"

namespace anomdiff::dem {

// Fills and settles (outlet closed) as run_silo would and writes the state at the moment the
// outlet would open, atomically, to `pile` (the checkpoint format, dem/checkpoint.hpp, with
// the preparation's kinetic_energy.csv rows). The preparation does not depend on the orifice,
// so one pile serves every orifice of a seed. Throws std::invalid_argument for bad settings or
// protocol.open_outlet = false.
PileSummary prepare_pile(const SiloConfig& config, const std::filesystem::path& pile);

// Reads the pile and checks it against config; throws std::invalid_argument naming the file
// and every differing setting ("RunSiloOptions.from_pile P: prepared with other settings:
// silo.grains (pile: 300, run: 200)"), or saying that the file is not a valid pile.
[[nodiscard]] Checkpoint read_pile(const std::filesystem::path& pile, const SiloConfig& config);

}  // namespace anomdiff::dem
