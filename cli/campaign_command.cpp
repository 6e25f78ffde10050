// `anomdiff campaign`: the seed paper's silo campaign (validation/campaign/campaign.hpp) —
// orifices x independent seeded runs, resumable, over MPI ranks or local processes, merged in
// seed order. Parses, builds the spec, calls the library and reports; docs/campaign.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/option_checks.hpp"
#include "cli/provenance.hpp"
#include "dem/params.hpp"
#include "validation/campaign/campaign.hpp"
#include "validation/campaign/campaign_mpi.hpp"

namespace anomdiff::cli {

namespace {

// The command's line in `anomdiff --help`.
constexpr const char* kCampaignHelp =
    "The seed paper's silo campaign: orifices x independent runs, resumable, over MPI ranks "
    "(mpirun -np N) or --jobs local processes, merged in seed order";

struct CampaignArgs {
  bool quick = false, full = false, quiet = false, no_png = false, clamp_normal_force = false;
  std::string out, floor;
  std::vector<double> orifices;
  int runs = 0, grains = 0, jobs = 1, threads_per_run = 1;
  unsigned long long seed = 0;
  double time = 0, width = 0, max_prep_time = 0, sample_dt = 0, checkpoint_every = -1,
         settle_ke = 0, follow_time = 0, floor_spacing = 0;
};

validation::CampaignSpec build_spec(const CampaignArgs& a, const CLI::App& cmd) {
  auto given = [&](const char* name) { return cmd.count(name) > 0; };
  validation::CampaignSpec s =
      a.quick ? validation::quick_campaign_spec() : validation::full_campaign_spec();
  if (given("--orifices")) s.orifices = a.orifices;
  if (given("--runs")) s.runs = a.runs;
  if (given("--seed")) s.base_seed = a.seed;
  if (given("--grains")) s.silo.silo.grains = a.grains;
  if (given("--width")) s.silo.silo.width = a.width;
  if (given("--time")) s.silo.protocol.discharge_time = a.time;
  if (given("--max-prep-time")) s.silo.protocol.max_preparation_time = a.max_prep_time;
  if (given("--settle-ke")) s.silo.protocol.settle_ke_per_grain = a.settle_ke;
  if (given("--sample-dt")) s.silo.output.sample_dt = a.sample_dt;
  if (given("--checkpoint-every")) s.silo.output.checkpoint_every = a.checkpoint_every;
  if (given("--follow-time")) s.silo.output.follow_time = a.follow_time;
  // The alternative readings of the sensitivity study (docs/results/sensitivity.md).
  if (given("--floor")) s.silo.silo.floor = dem::floor_layout_from_string(a.floor);
  if (given("--floor-spacing")) {
    s.silo.silo.floor_spacing = a.floor_spacing;
    if (!given("--floor")) s.silo.silo.floor = dem::FloorLayout::kUniform;
  }
  if (given("--clamp-normal-force")) s.silo.contact.clamp_normal_force = true;
  s.silo.output.png = !a.no_png;
  return s;
}

void run(const CampaignArgs& a, const CLI::App& cmd) {
  if (a.out.empty()) throw std::invalid_argument("--out DIR is required");
  validation::CampaignOptions exec;
  exec.jobs = a.jobs;
  exec.threads_per_run = a.threads_per_run;
  exec.quiet = a.quiet;
  exec.provenance = provenance(kCampaignUnits);
  try {
    const validation::CampaignSpec spec = build_spec(a, cmd);
    if (a.jobs >= 1 && a.threads_per_run >= 1 && !validation::mpi_world().active) {
      warn_above_cpus("campaign", "--jobs x --threads-per-run", a.jobs * a.threads_per_run);
    }
    validation::run_campaign(spec, a.out, exec);
    if (validation::mpi_world().rank != 0 || a.quiet) return;
    std::printf("campaign: %zu orifices x %d runs x %d grains, %.4g tau: %s/merged/\n",
                spec.orifices.size(), spec.runs, spec.silo.silo.grains,
                spec.silo.protocol.discharge_time, a.out.c_str());
    std::printf("%-8s %-5s %s\n", "orifice", "runs", "flow rate [grains/tau], mean +- s.e.");
    std::ifstream in(std::filesystem::path(a.out) / "merged" / "campaign.json");
    const nlohmann::json merged = nlohmann::json::parse(in);
    for (const nlohmann::json& o : merged.at("orifices")) {
      std::printf("%-8g %-5ld %.4f +- %.4f\n", o["orifice"].get<double>(), o["runs"].get<long>(),
                  o["flow_rate_mean"].get<double>(), o["flow_rate_sem"].get<double>());
    }
  } catch (const validation::CampaignInterrupted& e) {
    throw Interrupted(e.what());
  }
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  auto args = std::make_shared<CampaignArgs>();
  CLI::App* cmd = app.add_subcommand("campaign", kCampaignHelp);
  auto* quick = cmd->add_flag("--quick", args->quick,
                              "3 orifices x 2 runs x 2000 grains, 20 tau (minutes on 2 cores)");
  cmd->add_flag("--full", args->full,
                "the paper's scale: 3.8, 11, 16 d x 20 runs x 5000 grains, 50 tau (default)")
      ->excludes(quick);
  cmd->add_option("--out", args->out, "campaign directory (runs/, merged/); re-run to resume");
  cmd->add_option("--orifices", args->orifices, "orifice widths [d]")->delimiter(',');
  cmd->add_option("--runs", args->runs, "independent runs per orifice");
  cmd->add_option("--grains", args->grains, "grains per run");
  cmd->add_option("--time", args->time, "discharge time after the opening [tau]");
  cmd->add_option("--seed", args->seed, "seed of the first run (runs use seed, seed+1, ...)");
  cmd->add_option("--width", args->width, "silo width [d]");
  cmd->add_option("--max-prep-time", args->max_prep_time, "cap on filling + settling [tau]");
  cmd->add_option("--settle-ke", args->settle_ke, "settling threshold, KE per grain [m g d]");
  cmd->add_option("--sample-dt", args->sample_dt, "trajectory sampling interval [tau]");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "checkpoint interval of each run [tau]");
  cmd->add_option("--follow-time", args->follow_time,
                  "follow a grain this long after it left the window [tau]");
  cmd->add_option("--floor", args->floor, "closed floor: rough (default) or uniform");
  cmd->add_option("--floor-spacing", args->floor_spacing,
                  "centre spacing of a uniform floor's grains [d] (implies --floor uniform)");
  cmd->add_flag("--clamp-normal-force", args->clamp_normal_force,
                "clamp F_n at 0 (LAMMPS limit_damping); default: Eq. 1 as printed");
  cmd->add_option("--jobs", args->jobs, "local worker processes (without mpirun)")
      ->capture_default_str();
  cmd->add_option("--threads-per-run", args->threads_per_run, "threads of each run")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress on stderr, no table on stdout");
  cmd->add_flag("--no-png", args->no_png, "no per-run heat map (the merged ones are drawn)");
  cmd->callback([args, cmd]() { run(*args, *cmd); });
}

}  // namespace anomdiff::cli
