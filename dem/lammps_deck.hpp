// `anomdiff silo --lammps-deck DIR`: the silo of a configuration as a self-contained LAMMPS
// input, for silos that outgrow one machine (10^5 grains and more: LAMMPS runs on any cluster).
// DIR receives
//   initial.data   the t = 0 state SiloSimulation(config) starts from: the lattice with its
//                  Gaussian velocities, the walls as fixed grains typed 2 (kept), 3 (hopper
//                  and lid) and 4 (the floor grains the orifice removes);
//   model.lmp      the contact law and integrator of the configuration (docs/dem_lammps.md,
//                  "Parameter mapping");
//   prepare.lmp    fill and settle by anomdiff's criterion, write pile.data;
//   discharge.lmp  open the outlet, discharge with reinsertion on the free surface, write the
//                  exits (exits.txt: "t count") and the grains' trajectories
//                  (trajectories.lammpstrj, every sample_dt: what `anomdiff fit` reads);
//   grain.mol      the grain fix deposit reinserts;
//   run.sh         the two LAMMPS runs with the configuration's values (LMP=... picks lmp);
// the decks are bench/peers' (the whole-run check, docs/dem_lammps.md "Whole-run
// verification", runs the same ones). What LAMMPS cannot express is refused before anything is
// written: polydispersity or wall grains other than 1 d (LAMMPS's Hertz law scales with
// sqrt(R_eff), ours does not), no reinsertion, zero normal damping with tangential damping.
#pragma once

#include <filesystem>
#include <string>

#include "dem/params.hpp"

namespace anomdiff::dem {

// The pair_style/pair_coeff lines and the integrator of `config` (model.lmp's text). Throws
// std::invalid_argument naming the field LAMMPS cannot reproduce.
[[nodiscard]] std::string lammps_model(const SiloConfig& config);

// Writes the deck into `dir` (created if missing; each file whole, core/atomic_file.hpp).
// Throws std::invalid_argument for a configuration LAMMPS cannot reproduce (naming the
// field), std::ios_base::failure when a file cannot be written.
void write_lammps_deck(const SiloConfig& config, const std::filesystem::path& dir);

namespace detail {
extern const char* const kLammpsPrepareDeck;    // bench/peers/dem_silo_protocol_prepare.lmp
extern const char* const kLammpsDischargeDeck;  // bench/peers/dem_silo_protocol.lmp
extern const char* const kLammpsGrainMolecule;  // bench/peers/dem_silo_grain.mol
}  // namespace detail

}  // namespace anomdiff::dem
