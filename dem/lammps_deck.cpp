#include "dem/lammps_deck.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/atomic_file.hpp"
#include "dem/config_json.hpp"
#include "dem/simulation.hpp"

namespace anomdiff::dem {

namespace {

constexpr long kChunkSteps = 80;  // steps between exit checks, as the whole-run check (0.01 tau)

[[noreturn]] void not_expressible(const std::string& field, const std::string& why) {
  throw std::invalid_argument("SiloConfig." + field + ": the LAMMPS deck cannot reproduce it (" +
                              why + ")");
}

void require_expressible(const SiloConfig& c) {
  if (c.silo.polydispersity != 0.0) {
    not_expressible("silo.polydispersity",
                    "LAMMPS's Hertz law scales with sqrt(R_eff) of each pair, ours does not: "
                    "the stiffness maps to one value for equal disks only");
  }
  if (c.silo.wall_grain_diameter != 1.0) {
    not_expressible("silo.wall_grain_diameter", "grain-wall pairs would need their own stiffness");
  }
  if (c.silo.density != 1.0) not_expressible("silo.density", "the decks set every mass to 1");
  if (!c.protocol.reinsert) not_expressible("protocol.reinsert", "the deck always reinserts");
  if (!c.protocol.open_outlet) not_expressible("protocol.open_outlet", "the deck always opens");
  if (!(c.contact.gamma_n > 0.0)) {
    not_expressible("contact.gamma_n",
                    "LAMMPS's tangential damping is a multiple of the normal damping");
  }
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// 1 mobile, 2 the walls that stay, 3 hopper and lid, 4 the floor grains the orifice removes
// (the rule of SiloSimulation::open_outlet: the grain reaches into |x| < D/2).
int wall_type(const WallGrains& w, std::size_t k, double orifice) {
  if (w.group[k] == WallGroup::kHopper || w.group[k] == WallGroup::kPlug) return 3;
  if (w.group[k] == WallGroup::kBottom && std::abs(w.x[k]) - w.radius[k] < 0.5 * orifice - 1e-9) {
    return 4;
  }
  return 2;
}

std::string initial_data(const SiloConfig& c, const SiloSimulation& sim) {
  const SiloSimulation::State s = sim.state();
  const Particles& p = s.particles;
  const WallGrains& w = s.walls;
  std::ostringstream out;
  out.precision(17);
  out << "anomdiff silo at t = 0 (anomdiff, dem/lammps_deck.hpp)\n\n"
      << p.size() + w.size() << " atoms\n4 atom types\n\n"
      << -0.5 * c.silo.width - 2.0 << ' ' << 0.5 * c.silo.width + 2.0 << " xlo xhi\n"
      << -c.protocol.exit_depth - 4.0 << ' ' << sim.geometry().top_y + 5.0
      << " ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    out << i + 1 << " 1 " << 2 * p.radius[i] << " 1 " << p.x[i] << ' ' << p.y[i] << " 0\n";
  }
  for (std::size_t k = 0; k < w.size(); ++k) {
    out << p.size() + k + 1 << ' ' << wall_type(w, k, c.silo.orifice) << ' ' << 2 * w.radius[k]
        << " 1 " << w.x[k] << ' ' << w.y[k] << " 0\n";
  }
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    out << i + 1 << ' ' << p.vx[i] << ' ' << p.vy[i] << " 0 0 0 " << p.omega[i] << '\n';
  }
  for (std::size_t k = 0; k < w.size(); ++k) out << p.size() + k + 1 << " 0 0 0 0 0 0\n";
  return out.str();
}

std::string run_script(const SiloConfig& c, const SiloSimulation& sim) {
  const double dt = c.integrator.dt;
  // LAMMPS seeds are positive 31-bit integers.
  const std::uint64_t seed = c.protocol.seed % 2147483646u + 1u;
  std::ostringstream s;
  s << "#!/bin/sh\n"
       "# The silo of config.json in LAMMPS (written by anomdiff: dem/lammps_deck.hpp): fill and\n"
       "# settle (prepare.lmp -> pile.data), then discharge (discharge.lmp -> exits.txt,\n"
       "# trajectories.lammpstrj). LMP names the LAMMPS command, e.g. LMP=\"mpirun -np 64 lmp\".\n"
       "set -e\ncd \"$(dirname \"$0\")\"\nLMP=\"${LMP:-lmp}\"\n"
    << "$LMP -in prepare.lmp -var data initial.data -var model model.lmp -var ysettle "
    << number(sim.geometry().hopper_y - 1.0) << " -var keset "
    << number(c.protocol.settle_ke_per_grain) << " -var capsteps "
    << std::lround(c.protocol.max_preparation_time / dt)
    << " -var out pile.data -var info prepare.txt -log prepare.log -screen none\n"
    << "$LMP -in discharge.lmp -var data pile.data -var model model.lmp -var mol grain.mol"
    << " -var open_hi 4 -var exit_y " << number(-c.protocol.exit_depth) << " -var xins "
    << number(0.5 * c.silo.width - 0.5) << " -var ytop " << number(sim.geometry().top_y)
    << " -var chunk " << kChunkSteps << " -var nchunks "
    << std::lround(c.protocol.discharge_time / dt / kChunkSteps) << " -var dump_every "
    << std::max(1L, std::lround(c.output.sample_dt / dt))
    << " -var dump trajectories.lammpstrj -var exits exits.txt -var seed " << seed
    << " -var dump_group mobile -var dump_time yes -log discharge.log -screen none\n";
  return s.str();
}

}  // namespace

std::string lammps_model(const SiloConfig& c) {
  require_expressible(c);
  const ContactParams& k = c.contact;
  std::string torque =
      k.lever_arm == LeverArm::kLammps
          ? "# Torque arm R - xi/2, as this configuration's lever_arm = lammps.\n"
          : "# Torque arm: LAMMPS uses R - xi/2, this configuration R (lever_arm = " +
                std::string(to_string(k.lever_arm)) +
                "): O(xi/d) ~ 1 % of the torque (docs/dem_lammps.md, two-disk check).\n";
  return "# The contact law and integrator of the configuration (docs/dem_lammps.md, "
         "\"Parameter mapping\").\n"
         "# Hertz: F_n = k sqrt(R_eff xi) xi with R_eff = 1/4, so k = k_n / sqrt(1/4) = 2 k_n;\n"
         "# damping velocity eta_n = gamma_n; tangential linear_nohistory x_gamma_t = gamma_s /"
         " gamma_n, mu.\n" +
         torque + "pair_style      granular\npair_coeff      * * hertz " + number(2.0 * k.kn) +
         ' ' + number(k.gamma_n) + " tangential linear_nohistory " + number(k.gamma_s / k.gamma_n) +
         ' ' + number(k.mu) + " damping velocity" + (k.clamp_normal_force ? " limit_damping" : "") +
         "\nneighbor        " + number(c.integrator.skin) +
         " bin\n"
         "neigh_modify    delay 0 every 1 check yes exclude group walls walls\n"
         "fix             nve mobile nve/sphere disc\n"
         "fix             grav mobile gravity 1.0 vector 0 -1 0\n"
         "fix             flat all enforce2d\n"
         "timestep        " +
         number(c.integrator.dt) + "\n";
}

void write_lammps_deck(const SiloConfig& config, const std::filesystem::path& dir) {
  validate(config);
  const std::string model = lammps_model(config);  // refuses before anything is written
  const SiloSimulation sim(config);
  std::filesystem::create_directories(dir);
  core::write_file_atomically(dir / "config.json", config_json_text(config));
  core::write_file_atomically(dir / "initial.data", initial_data(config, sim));
  core::write_file_atomically(dir / "model.lmp", model);
  core::write_file_atomically(dir / "prepare.lmp", detail::kLammpsPrepareDeck);
  core::write_file_atomically(dir / "discharge.lmp", detail::kLammpsDischargeDeck);
  core::write_file_atomically(dir / "grain.mol", detail::kLammpsGrainMolecule);
  const std::filesystem::path run = dir / "run.sh";
  core::write_file_atomically(run, run_script(config, sim));
  std::filesystem::permissions(run,
                               std::filesystem::perms::owner_exec |
                                   std::filesystem::perms::group_exec |
                                   std::filesystem::perms::others_exec,
                               std::filesystem::perm_options::add);
}

}  // namespace anomdiff::dem
