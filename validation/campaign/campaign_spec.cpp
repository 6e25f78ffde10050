#include "validation/campaign/campaign_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "dem/config_json.hpp"

namespace anomdiff::validation {

namespace {

// The paper follows the velocity profile "from the moment when the outlet is opened until the
// moment when the velocity profile becomes stationary" but gives no duration. 50 tau: at the
// measured 2D flow rates (~30 grains/tau at 11 d, ~54 at 16 d, docs/dem.md) the pile above the
// window is renewed about once (11 d: 1500 grains of 5000), so the opening transient has
// passed the 20 x 20 d window for the large orifices with 25 2-tau field windows to show it;
// for 3.8 d (~4 grains/tau) it is the paper's point that the stationary regime comes much later
// (claim 13), and the field windows show how far it got. docs/campaign.md.
constexpr double kFullDischargeTime = 50.0;   // [tau]
constexpr double kFullCheckpointEvery = 5.0;  // [tau]: ~15 s of wall clock at 1.5e7 p-steps/s
constexpr double kQuickDischargeTime = 20.0;  // [tau], fixed for the quick spec
// Grains are followed beyond the window for the longest lag the claims use, half the stationary
// span (validation/cases/silo_evidence.hpp): tracks cut at the window's edge would keep only the
// grains that lag behind the flow at long lags (docs/validation.md "survivor bias").
constexpr double kFullFollowTime = 20.0;       // [tau]
constexpr double kQuickFollowTime = 10.0;      // [tau]
constexpr double kQuickCheckpointEvery = 5.0;  // [tau]

nlohmann::json comparable(nlohmann::json config) {
  config["output"].erase("checkpoint_every");  // changes no result file (docs/dem.md)
  return config;
}

// "silo.grains: 2000 in config.json, 5000 in the spec"
std::string first_difference(const nlohmann::json& disk, const nlohmann::json& spec) {
  for (auto it = spec.begin(); it != spec.end(); ++it) {
    if (!disk.contains(it.key())) return it.key() + ": missing in config.json";
    const nlohmann::json& d = disk[it.key()];
    if (!it->is_object()) {
      if (d != *it)
        return it.key() + ": " + d.dump() + " in config.json, " + it->dump() + " in the spec";
      continue;
    }
    for (auto kt = it->begin(); kt != it->end(); ++kt) {
      const std::string name = it.key() + "." + kt.key();
      if (!d.contains(kt.key())) return name + ": missing in config.json";
      if (d[kt.key()] != *kt) {
        return name + ": " + d[kt.key()].dump() + " in config.json, " + kt->dump() + " in the spec";
      }
    }
  }
  return "extra settings in config.json";
}

}  // namespace

namespace {

// What the full and the quick campaign share: the paper's three orifices, seeds from 1, the
// paper's 50 d wide silo; `runs` runs of `grains` grains discharged for `discharge_time`.
CampaignSpec paper_silo_campaign(int runs, int grains, double discharge_time) {
  CampaignSpec s;
  s.orifices = {3.8, 11.0, 16.0};
  s.runs = runs;
  s.base_seed = 1;
  s.silo.silo.grains = grains;
  s.silo.silo.width = 50.0;
  s.silo.protocol.discharge_time = discharge_time;
  return s;
}

}  // namespace

CampaignSpec full_campaign_spec() {
  CampaignSpec s = paper_silo_campaign(20, 5000, kFullDischargeTime);
  s.silo.output.checkpoint_every = kFullCheckpointEvery;
  s.silo.output.lammps_dump = false;  // 60 runs: trajectories.csv is what `anomdiff fit` reads
  s.silo.output.follow_time = kFullFollowTime;
  return s;
}

CampaignSpec quick_campaign_spec() {
  CampaignSpec s = paper_silo_campaign(2, 2000, kQuickDischargeTime);
  s.silo.output.sample_dt = 0.01;
  s.silo.output.window_width = 20.0;
  s.silo.output.window_height = 20.0;
  s.silo.output.window_centre_y = -1.0;  // the middle of the settled pile
  s.silo.output.follow_time = kQuickFollowTime;
  s.silo.output.checkpoint_every = kQuickCheckpointEvery;
  return s;
}

void validate(const CampaignSpec& spec) {
  if (spec.orifices.empty()) throw std::invalid_argument("CampaignSpec.orifices: empty");
  for (std::size_t i = 0; i < spec.orifices.size(); ++i) {
    const double o = spec.orifices[i];
    if (!(o > 0.0) || !std::isfinite(o)) {
      throw std::invalid_argument("CampaignSpec.orifices[" + std::to_string(i) +
                                  "] = " + std::to_string(o) + ": must be > 0");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (orifice_name(spec.orifices[j]) == orifice_name(o)) {
        throw std::invalid_argument("CampaignSpec.orifices: " + orifice_name(o) + " given twice");
      }
    }
  }
  if (spec.runs < 1) {
    throw std::invalid_argument("CampaignSpec.runs = " + std::to_string(spec.runs) +
                                ": must be >= 1");
  }
  dem::SiloConfig probe = spec.silo;
  probe.silo.orifice = spec.orifices.front();
  dem::validate(probe);
}

std::string orifice_name(double orifice) {
  char name[32];
  std::snprintf(name, sizeof name, "D%g", orifice);
  return name;
}

std::string run_name(const CampaignRun& run) {
  char seed[32];
  std::snprintf(seed, sizeof seed, "seed%04llu", static_cast<unsigned long long>(run.seed));
  return orifice_name(run.orifice) + "/" + seed;
}

std::vector<CampaignRun> campaign_runs(const CampaignSpec& spec, const std::filesystem::path& dir) {
  std::vector<CampaignRun> runs;
  runs.reserve(static_cast<std::size_t>(std::max(0, spec.runs)) * spec.orifices.size());
  for (int r = 0; r < spec.runs; ++r) {
    for (double orifice : spec.orifices) {
      CampaignRun run{orifice, r, spec.base_seed + static_cast<std::uint64_t>(r), {}};
      run.dir = dir / "runs" / run_name(run);
      runs.push_back(run);
    }
  }
  return runs;
}

dem::SiloConfig run_config(const CampaignSpec& spec, const CampaignRun& run) {
  dem::SiloConfig c = spec.silo;
  c.silo.orifice = run.orifice;
  c.protocol.seed = run.seed;
  return c;
}

RunState inspect_run(const CampaignSpec& spec, const CampaignRun& run) {
  const std::filesystem::path config = run.dir / "config.json";
  if (!std::filesystem::exists(config)) return RunState::kAbsent;
  nlohmann::json disk;
  try {
    std::ifstream in(config);
    disk = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("campaign run " + run_name(run) + ": " + config.string() + ": " +
                                e.what());
  }
  const nlohmann::json expected =
      comparable(nlohmann::json::parse(dem::config_json_text(run_config(spec, run))));
  if (!disk.is_object() || !disk.contains("output") || !disk["output"].is_object()) {
    throw std::invalid_argument("campaign run " + run_name(run) + ": " + config.string() +
                                ": not a silo configuration");
  }
  disk = comparable(disk);
  if (disk != expected) {
    throw std::invalid_argument(
        "campaign run " + run_name(run) + " (" + run.dir.string() +
        ") was made with other settings: " + first_difference(disk, expected) +
        "; use another campaign directory or the settings it was made with");
  }
  if (std::filesystem::exists(run.dir / "summary.json")) {
    // A finished run is never recomputed: one that lost an output would make validate fail
    // later (issue 14, item 12), so it is refused here, naming what is missing.
    std::vector<std::string> outputs = {"trajectories.csv",   "kinetic_energy.csv",
                                        "velocity_field.csv", "exits.csv",
                                        "surface.csv",        "flow_rate.csv"};
    if (disk["output"].value("lammps_dump", true)) outputs.emplace_back("trajectories.lammpstrj");
    for (const std::string& name : outputs) {
      if (!std::filesystem::is_regular_file(run.dir / name)) {
        throw std::invalid_argument("campaign run " + run_name(run) + " (" + run.dir.string() +
                                    ") is finished (summary.json) but has lost " + name +
                                    "; remove that directory to run it again");
      }
    }
    return RunState::kFinished;
  }
  if (std::filesystem::exists(run.dir / "checkpoint.bin") ||
      std::filesystem::exists(run.dir / "checkpoint.prev.bin")) {
    return RunState::kInterrupted;
  }
  return RunState::kStarted;
}

nlohmann::json to_json(const CampaignSpec& spec) {
  nlohmann::json j;
  j["orifices"] = spec.orifices;
  j["runs"] = spec.runs;
  j["base_seed"] = spec.base_seed;
  j["silo"] = nlohmann::json::parse(dem::config_json_text(spec.silo));
  j["silo"]["silo"].erase("orifice");   // per run
  j["silo"]["protocol"].erase("seed");  // per run
  return j;
}

CampaignSpec campaign_spec_from_json(const nlohmann::json& j) {
  CampaignSpec s;
  try {
    s.orifices = j.at("orifices").get<std::vector<double>>();
    s.runs = j.at("runs").get<int>();
    s.base_seed = j.at("base_seed").get<std::uint64_t>();
    nlohmann::json silo = j.at("silo");
    silo["silo"]["orifice"] = s.orifices.empty() ? 1.0 : s.orifices.front();
    silo["protocol"]["seed"] = s.base_seed;
    s.silo = dem::parse_config_json(silo.dump());
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("campaign spec: ") + e.what());
  }
  return s;
}

}  // namespace anomdiff::validation
