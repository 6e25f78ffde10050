// The silo campaign of the seed paper (Sec. "Velocity profiles and probability density
// functions": orifices of 3.8, 11 and 16 d, "for each orifice size we perform 20 independent
// simulations and average them"): what to run, where each run lives, and whether a run
// directory on disk belongs to the spec. docs/campaign.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dem/params.hpp"

namespace anomdiff::validation {

struct CampaignSpec {
  std::vector<double> orifices{3.8, 11.0, 16.0};
  int runs = 20;  // independent runs per orifice (seeds base_seed + 0..runs-1)
  std::uint64_t base_seed = 1;
  dem::SiloConfig silo;  // everything else: grains 5000, width 50, discharge time, sampling...
};

// The paper's scale: 3 orifices x 20 runs x 5000 grains, width 50 d, 50 tau of discharge
// (docs/campaign.md: why 50 tau), paper defaults otherwise; no LAMMPS dump (disk: ~70 MB of
// trajectories.csv per run), a checkpoint every 5 tau.
[[nodiscard]] CampaignSpec full_campaign_spec();
// Minutes on 2 cores, fixed so that other modules can rely on it (docs/campaign.md): 3 orifices x 2
// runs (seeds 1, 2) x 2000 grains, width 50 d, 20 tau of discharge, sample_dt 0.01 tau, 20 x 20 d
// window at the pile centre.
[[nodiscard]] CampaignSpec quick_campaign_spec();

// Throws std::invalid_argument naming the field: no orifice, an orifice <= 0 or repeated,
// runs < 1, or an invalid silo configuration (dem::validate).
void validate(const CampaignSpec& spec);

struct CampaignRun {
  double orifice;
  int run;             // 0 .. runs-1
  std::uint64_t seed;  // base_seed + run
  std::filesystem::path dir;
};

// Every run of the spec in seed order (run index, then orifice in the spec's order), with its
// directory under `dir`: DIR/runs/D<orifice>/seed<seed, 4 digits>, e.g. DIR/runs/D11/seed0001.
[[nodiscard]] std::vector<CampaignRun> campaign_runs(const CampaignSpec& spec,
                                                     const std::filesystem::path& dir);
// "D11/seed0001": how messages and campaign.json name a run.
[[nodiscard]] std::string run_name(const CampaignRun& run);
// "D3.8": the orifice's folder name (%g of the width in d).
[[nodiscard]] std::string orifice_name(double orifice);

// The silo configuration of one run: the spec's, with the run's orifice and seed.
[[nodiscard]] dem::SiloConfig run_config(const CampaignSpec& spec, const CampaignRun& run);

// What a run directory holds.
enum class RunState {
  kAbsent,       // nothing there (or no config.json): start from scratch
  kStarted,      // config.json matches but no checkpoint: killed before the first one; restart
  kInterrupted,  // config.json matches and a checkpoint exists: resume
  kFinished,     // summary.json exists and config.json matches: never recomputed
};
// Throws std::invalid_argument naming the run, its directory and the first differing setting
// when config.json there differs from run_config(spec, run) (checkpoint_every aside: it changes
// no result), or when config.json cannot be parsed.
[[nodiscard]] RunState inspect_run(const CampaignSpec& spec, const CampaignRun& run);

// The spec as JSON (DIR/campaign_spec.json, campaign.json) and back; from_json throws
// std::invalid_argument naming the missing key.
[[nodiscard]] nlohmann::json to_json(const CampaignSpec& spec);
[[nodiscard]] CampaignSpec campaign_spec_from_json(const nlohmann::json& j);

}  // namespace anomdiff::validation
