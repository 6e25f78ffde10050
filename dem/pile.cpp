#include "dem/pile.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/atomic_file.hpp"
#include "dem/config_json.hpp"
#include "dem/detail/json_forms.hpp"
#include "dem/memory_estimate.hpp"
#include "dem/silo_outputs.hpp"
#include "dem/simulation.hpp"

namespace anomdiff::dem {

Checkpoint read_pile(const std::filesystem::path& pile, const SiloConfig& config) {
  std::optional<Checkpoint> ck = read_checkpoint_file(pile);
  if (!ck) {
    throw std::invalid_argument("RunSiloOptions.from_pile " + pile.string() +
                                ": missing, truncated, corrupted or of another version");
  }
  if (ck->simulation.phase != static_cast<int>(Phase::kPreparation)) {
    throw std::invalid_argument("RunSiloOptions.from_pile " + pile.string() +
                                ": a run checkpoint, not a prepared pile (prepare_pile)");
  }
  nlohmann::json theirs;
  try {
    theirs = preparation_settings(config_from_json(nlohmann::json::parse(ck->config_json)));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("RunSiloOptions.from_pile " + pile.string() +
                                ": bad configuration: " + e.what());
  }
  const nlohmann::json ours = preparation_settings(config);
  std::string diffs;
  for (auto sec = ours.begin(); sec != ours.end(); ++sec) {
    for (auto key = sec->begin(); key != sec->end(); ++key) {
      const nlohmann::json& other = theirs[sec.key()][key.key()];
      if (other != key.value()) {
        diffs += " " + sec.key() + "." + key.key() + " (pile: " + other.dump() +
                 ", run: " + key.value().dump() + ")";
      }
    }
  }
  if (!diffs.empty()) {
    throw std::invalid_argument("RunSiloOptions.from_pile " + pile.string() +
                                ": prepared with other settings:" + diffs);
  }
  return *std::move(ck);
}

PileSummary prepare_pile(const SiloConfig& config, const std::filesystem::path& pile) {
  validate(config);
  check_memory(config);  // before the simulation allocates anything
  if (!config.protocol.open_outlet) {
    throw std::invalid_argument(
        "ProtocolParams.open_outlet = false: a pile is the state at the opening");
  }
  const auto start = std::chrono::steady_clock::now();
  omp_set_num_threads(config.output.threads);
  SiloSimulation sim(config);
  sim.hold_before_opening(true);
  const long energy_steps =
      std::max(1L, std::lround(config.output.energy_dt / config.integrator.dt));
  // The rows run_silo writes before the opening step: t = 0 and every energy_dt.
  Checkpoint ck;
  ck.energy_rows = SiloOutputs::energy_row(sim, energy_steps);
  auto last = start;
  while (true) {
    // Unobserved steps may run the next step's drift in their force pass (the same bits).
    const long next = sim.steps() + 1;
    sim.step(next % energy_steps == 0 || (!config.output.quiet && next % 1000 == 0));
    if (sim.ready_to_open()) break;  // the opening step's row is written after the opening
    ck.energy_rows += SiloOutputs::energy_row(sim, energy_steps);
    if (!config.output.quiet && sim.steps() % 1000 == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last).count() >= 2.0) {
        last = now;
        std::fprintf(
            stderr, "silo: preparing pile, t = %.2f tau, KE/N = %.3g m g d\n", sim.time(),
            sim.system().kinetic_energy() / static_cast<double>(sim.system().particles.size()));
      }
    }
  }
  ck.config_json = config_json_text(config);
  ck.simulation = sim.state();
  core::write_file_atomically(pile, serialize(ck));
  const double n = static_cast<double>(sim.system().particles.size());
  PileSummary r;
  r.preparation_time = sim.time();
  r.settled = sim.settled();
  r.ke_per_grain_at_opening = sim.system().kinetic_energy() / n;
  r.grains = config.silo.grains;
  r.seed = config.protocol.seed;
  r.width = config.silo.width;
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace anomdiff::dem
