// `anomdiff silo`: the seed paper's 2D silo discharge (dem/run_silo.hpp). Parses, fills a
// dem::SiloConfig, calls the library and reports; no physics here.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/atomic_output.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/option_checks.hpp"
#include "cli/provenance.hpp"
#include "cli/version.hpp"
#include "dem/config_json.hpp"
#include "dem/h5md_writer.hpp"
#include "dem/lammps_deck.hpp"
#include "dem/params.hpp"
#include "dem/pile.hpp"
#include "dem/run_silo.hpp"

namespace anomdiff::cli {

namespace {

struct SiloArgs {
  dem::SiloConfig config;
  std::vector<double> window;  // W H [centre_y]
  std::string out, resume, json, lever_arm = "radius", floor = "rough", prepare_pile, from_pile;
  std::string lammps_deck;
  bool no_reinsert = false, no_png = false, no_dump = false;
  bool h5md = false;  // --h5md: trajectories.h5md beside trajectories.csv, at the end
};

void apply(SiloArgs& a, const CLI::App& cmd) {
  auto given = [&](const char* name) { return cmd.count(name) > 0; };
  dem::SiloConfig& c = a.config;
  if (given("--window")) {
    if (a.window.size() < 2 || a.window.size() > 3) {
      throw std::invalid_argument("--window: expects W H [CENTRE_Y] in d");
    }
    c.output.window_width = a.window[0];
    c.output.window_height = a.window[1];
    if (a.window.size() == 3) c.output.window_centre_y = a.window[2];
  }
  if (given("--lever-arm")) c.contact.lever_arm = dem::lever_arm_from_string(a.lever_arm);
  if (given("--floor")) c.silo.floor = dem::floor_layout_from_string(a.floor);
  if (given("--floor-spacing") && !given("--floor")) c.silo.floor = dem::FloorLayout::kUniform;
  if (given("--no-reinsert")) c.protocol.reinsert = false;
  if (given("--no-lammps-dump")) c.output.lammps_dump = false;
  if (a.no_png) c.output.png = false;
}

// --prepare-pile FILE: fill and settle only, write the pile; no output directory.
void prepare(SiloArgs& a, const CLI::App& cmd) {
  for (const char* other : {"--out", "--resume", "--from-pile"}) {
    if (cmd.count(other) > 0) {
      throw std::invalid_argument(std::string("--prepare-pile: ") + other +
                                  " does not apply (a pile is prepared without a run)");
    }
  }
  apply(a, cmd);
  dem::validate(a.config);  // a bad --threads is refused before the warning below
  warn_above_cpus("silo", "--threads", a.config.output.threads);
  const dem::PileSummary pile = dem::prepare_pile(a.config, a.prepare_pile);
  nlohmann::json r = nlohmann::json::parse(dem::pile_json_text(pile));
  r["pile"] = a.prepare_pile;
  r["provenance"] = provenance(kSiloUnits);
  if (!a.json.empty()) {
    AtomicOutput out(a.json);
    out.stream() << r.dump(2) << '\n';
    out.commit();
  }
  if (!a.config.output.quiet) {
    std::printf("silo: pile %s: %d grains, seed %s, prepared for %.2f tau, settled %s\n",
                a.prepare_pile.c_str(), a.config.silo.grains, r["seed"].dump().c_str(),
                pile.preparation_time, pile.settled ? "yes" : "no");
  }
}

// --lammps-deck DIR: the configuration as a LAMMPS input (dem/lammps_deck.hpp); nothing runs.
void write_deck(SiloArgs& a, const CLI::App& cmd) {
  for (const char* other : {"--out", "--resume", "--from-pile", "--prepare-pile", "--json"}) {
    if (cmd.count(other) > 0) {
      throw std::invalid_argument(std::string("--lammps-deck: ") + other +
                                  " does not apply (the deck is written, nothing runs)");
    }
  }
  apply(a, cmd);
  dem::write_lammps_deck(a.config, a.lammps_deck);
  if (!a.config.output.quiet) {
    std::printf("silo: LAMMPS deck for orifice %.4g d, %d grains, %.4g tau in %s: run %s/run.sh\n",
                a.config.silo.orifice, a.config.silo.grains, a.config.protocol.discharge_time,
                a.lammps_deck.c_str(), a.lammps_deck.c_str());
  }
}

void run(SiloArgs& a, const CLI::App& cmd) {
  if (!a.lammps_deck.empty()) {
    write_deck(a, cmd);
    return;
  }
  if (!a.prepare_pile.empty()) {
    prepare(a, cmd);
    return;
  }
  dem::RunSiloOptions opt;
  if (!a.resume.empty() && !a.from_pile.empty()) {
    throw std::invalid_argument("--from-pile: not with --resume (the run's checkpoint has it)");
  }
  opt.from_pile = a.from_pile;
  if (!a.resume.empty()) {
    if (!a.out.empty() && a.out != a.resume) {
      throw std::invalid_argument("--out " + a.out + " differs from --resume " + a.resume);
    }
    opt.out_dir = a.resume;
    opt.resume = true;
    // Start from the run's own configuration; options given again override it and must match
    // (run_silo compares with the checkpoint and names any difference).
    std::ifstream in(opt.out_dir / "config.json");
    if (!in) throw std::invalid_argument("--resume " + a.resume + ": no config.json there");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument("--resume " + a.resume + "/config.json: " + e.what());
    }
    dem::SiloConfig base = dem::parse_config_json(j.dump());
    base.output.threads = a.config.output.threads;
    base.output.quiet = a.config.output.quiet;
    base.output.png = a.config.output.png;
    // Re-parse the given options on top of the run's configuration.
    SiloArgs again = a;
    again.config = base;
    auto set = [&](const char* name, auto& field, const auto& value) {
      if (cmd.count(name) > 0) field = value;
    };
    set("--orifice", again.config.silo.orifice, a.config.silo.orifice);
    set("--grains", again.config.silo.grains, a.config.silo.grains);
    set("--width", again.config.silo.width, a.config.silo.width);
    set("--time", again.config.protocol.discharge_time, a.config.protocol.discharge_time);
    set("--seed", again.config.protocol.seed, a.config.protocol.seed);
    set("--sample-dt", again.config.output.sample_dt, a.config.output.sample_dt);
    set("--follow-time", again.config.output.follow_time, a.config.output.follow_time);
    set("--checkpoint-every", again.config.output.checkpoint_every,
        a.config.output.checkpoint_every);
    set("--dt", again.config.integrator.dt, a.config.integrator.dt);
    set("--force-dt", again.config.integrator.force_dt, a.config.integrator.force_dt);
    set("--polydispersity", again.config.silo.polydispersity, a.config.silo.polydispersity);
    set("--clamp-normal-force", again.config.contact.clamp_normal_force,
        a.config.contact.clamp_normal_force);
    set("--reinsert-gap", again.config.protocol.reinsert_gap, a.config.protocol.reinsert_gap);
    set("--max-prep-time", again.config.protocol.max_preparation_time,
        a.config.protocol.max_preparation_time);
    set("--settle-ke", again.config.protocol.settle_ke_per_grain,
        a.config.protocol.settle_ke_per_grain);
    set("--floor-spacing", again.config.silo.floor_spacing, a.config.silo.floor_spacing);
    apply(again, cmd);
    a.config = again.config;
  } else {
    if (a.out.empty()) throw std::invalid_argument("--out DIR is required (or --resume DIR)");
    if (cmd.count("--orifice") == 0) throw std::invalid_argument("--orifice D is required");
    opt.out_dir = a.out;
    apply(a, cmd);
  }
  dem::validate(a.config);  // a bad --threads is refused before the warning below
  warn_above_cpus("silo", "--threads", a.config.output.threads);
  const dem::RunSiloResult r = dem::run_silo(a.config, opt);
  if (!r.completed) {
    if (!a.config.output.quiet) {
      std::fprintf(stderr,
                   "silo: signal %d at t = %.4f tau: checkpoint written; continue with "
                   "--resume %s\n",
                   r.signal, r.stopped_at, opt.out_dir.c_str());
    }
    throw Interrupted("");
  }
  if (a.h5md) {
    dem::write_h5md_trajectories(opt.out_dir / "trajectories.csv",
                                 opt.out_dir / "trajectories.h5md", a.config.output.sample_dt,
                                 kVersion);
  }
  nlohmann::json all = nlohmann::json::parse(dem::summary_json_text(r.summary));
  const nlohmann::json timing = nlohmann::json::parse(dem::timing_json_text(r.timing));
  for (auto it = timing.begin(); it != timing.end(); ++it) all[it.key()] = it.value();
  all["out"] = opt.out_dir.string();
  all["provenance"] = provenance(kSiloUnits);
  if (!a.json.empty()) {
    AtomicOutput out(a.json);
    out.stream() << all.dump(2) << '\n';
    out.commit();
  }
  if (!a.config.output.quiet) {
    const dem::SiloSummary& s = r.summary;
    char rate[96] = "undefined (no grain left in the flow-rate window)";
    if (s.flow) {
      std::snprintf(rate, sizeof rate, "%.4f +- %.4f grains/tau", s.flow->rate, s.flow->error);
    }
    std::printf(
        "silo: orifice %.4g d, %d grains, %.4g tau: discharged %ld, flow rate %s, fill height "
        "%.2f d (max change %.1f %%), airborne <= %ld, %.3g particle-steps/s\n",
        a.config.silo.orifice, a.config.silo.grains, a.config.protocol.discharge_time, s.discharged,
        rate, s.pile.fill_height_at_opening, 100.0 * s.pile.fill_height_max_relative_change,
        s.pile.airborne_max, r.timing.particle_steps_per_second);
    if (!s.flow) {
      std::fprintf(stderr, "silo: warning: no grain left in [%g, %g] tau: flow rate undefined\n",
                   s.flow_window.t0, s.flow_window.t1);
    }
  }
}

}  // namespace

void add_silo_command(CLI::App& app) {
  auto args = std::make_shared<SiloArgs>();
  dem::SiloConfig& c = args->config;
  CLI::App* cmd = app.add_subcommand(
      "silo", "2D silo discharge DEM (seed paper): trajectories, flow rate, velocity field");
  cmd->add_option("--orifice", c.silo.orifice, "outlet width D [d] (paper: 3.8, 11, 16)");
  cmd->add_option("--grains", c.silo.grains, "number of grains")->capture_default_str();
  cmd->add_option("--width", c.silo.width, "silo width [d]")->capture_default_str();
  cmd->add_option("--time", c.protocol.discharge_time, "simulated time after opening [tau]")
      ->capture_default_str();
  cmd->add_option("--seed", c.protocol.seed, "random seed")->capture_default_str();
  cmd->add_option("--window", args->window,
                  "trajectory window W H [CENTRE_Y] [d]; default 20 20, centred on the pile")
      ->expected(2, 3);
  cmd->add_option("--sample-dt", c.output.sample_dt, "trajectory sampling interval [tau]")
      ->capture_default_str();
  cmd->add_option("--follow-time", c.output.follow_time,
                  "keep writing a grain this long after it left the window [tau] (0: window only)")
      ->capture_default_str();
  cmd->add_option("--threads", c.output.threads,
                  "threads (the same results for any count; above the CPUs, slower than one)")
      ->capture_default_str();
  cmd->add_flag("--quiet", c.output.quiet, "no progress on stderr");
  cmd->add_option("--out", args->out, "output directory (must not hold a run)");
  cmd->add_option("--checkpoint-every", c.output.checkpoint_every,
                  "checkpoint interval [tau of simulated time]; 0: only on SIGINT/SIGTERM")
      ->capture_default_str();
  cmd->add_option("--resume", args->resume, "continue the run in this output directory");
  cmd->add_option("--json", args->json, "write the summary (with wall-clock figures) here");
  cmd->add_option("--dt", c.integrator.dt, "time step [tau]")->capture_default_str();
  cmd->add_flag("--force-dt", c.integrator.force_dt, "accept a dt above the contact-time limit");
  cmd->add_option("--polydispersity", c.silo.polydispersity, "diameters uniform in [1-p, 1+p] d")
      ->capture_default_str();
  cmd->add_option("--lever-arm", args->lever_arm,
                  "radius | contact_point | lammps (docs/interpretations.md)");
  cmd->add_flag("--clamp-normal-force", c.contact.clamp_normal_force,
                "clamp F_n at 0 (LAMMPS limit_damping); default: Eq. 1 as printed");
  cmd->add_option("--max-prep-time", c.protocol.max_preparation_time,
                  "cap on filling + settling [tau]; the outlet opens then, settled or not")
      ->capture_default_str();
  cmd->add_option("--settle-ke", c.protocol.settle_ke_per_grain,
                  "settled when the kinetic energy per grain is below this [m g d]")
      ->capture_default_str();
  cmd->add_flag("--no-reinsert", args->no_reinsert, "remove grains that leave instead");
  cmd->add_option("--reinsert-gap", c.protocol.reinsert_gap,
                  "a reinserted grain starts this far above its landing point [d]")
      ->capture_default_str();
  cmd->add_flag("--no-lammps-dump", args->no_dump, "skip trajectories.lammpstrj");
  cmd->add_flag("--no-png", args->no_png, "skip the gnuplot heat map");
  cmd->add_flag("--h5md", args->h5md,
                "also write trajectories.h5md (H5MD: OVITO, MDAnalysis) when the run completes");
  cmd->add_option("--floor", args->floor,
                  "rough (default: spacings 0.8-1 d, exact 3.8, 11, 16 d and any orifice) | "
                  "uniform (grains every --floor-spacing)");
  cmd->add_option("--floor-spacing", c.silo.floor_spacing,
                  "uniform floor: grains every this many d; (D + 1)/2 must be a multiple of it")
      ->capture_default_str();
  cmd->add_option("--prepare-pile", args->prepare_pile,
                  "only fill and settle (outlet closed) and write the pile to this file");
  cmd->add_option("--from-pile", args->from_pile,
                  "skip the preparation: open the outlet of this pile (same settings)");
  cmd->add_option("--lammps-deck", args->lammps_deck,
                  "write this configuration as a self-contained LAMMPS input into this directory "
                  "(run.sh; docs/dem_lammps.md) and run nothing");
  cmd->callback([args, cmd]() { run(*args, *cmd); });
}

}  // namespace anomdiff::cli
