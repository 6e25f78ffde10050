#include "validation/validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "validation/campaign/campaign.hpp"
#include "validation/cases/dem_verification.hpp"
#include "validation/cases/nlde_claims_cases.hpp"
#include "validation/cases/nlde_printed_solution_case.hpp"
#include "validation/cases/nlde_verification.hpp"
#include "validation/cases/qgaussian_cases.hpp"
#include "validation/cases/silo_claims.hpp"
#include "validation/cases/silo_run_data.hpp"
#include "validation/cases/stats_verification.hpp"
#include "validation/sensitivity.hpp"

namespace anomdiff::validation {

namespace {

struct FoundRun {
  std::uint64_t seed = 0;
  std::filesystem::path dir;
};

void scan(const std::filesystem::path& dir,
          int depth,
          std::map<double, std::vector<FoundRun>>& out) {
  if (is_silo_run(dir)) {
    const RunInfo info = read_run_info(dir);
    out[info.orifice].push_back({info.seed, dir});
    return;
  }
  if (depth == 0) return;
  std::vector<std::filesystem::path> children;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_directory()) children.push_back(entry.path());
  }
  std::sort(children.begin(), children.end());
  for (const auto& child : children) scan(child, depth - 1, out);
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file.string() + ": not JSON (" + e.what() + ")");
  }
}

std::string d_name(double orifice) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g d", orifice);
  return buffer;
}

void progress(const ValidationOptions& options, const std::string& text) {
  if (!options.quiet) std::fprintf(stderr, "validate: %s\n", text.c_str());
}

}  // namespace

void validate(const ValidationOptions& options) {
  if (options.jobs < 1) {
    throw InvalidParameter("validate", "jobs", options.jobs, "must be >= 1");
  }
  if (options.out_dir.empty()) {
    throw InvalidParameter("validate", "out_dir", 0.0, "must name a directory");
  }
  if (!options.campaign_dir.empty() && !std::filesystem::is_directory(options.campaign_dir)) {
    throw std::invalid_argument("validate: ValidationOptions.campaign_dir " +
                                options.campaign_dir.string() + " is not a directory");
  }
  if (!options.sensitivity.empty() && !std::filesystem::is_regular_file(options.sensitivity)) {
    throw std::invalid_argument("validate: ValidationOptions.sensitivity " +
                                options.sensitivity.string() +
                                " is not a file (anomdiff sensitivity writes sensitivity.json)");
  }
  if (!options.campaign_dir.empty() && options.silo_claims) {
    require_silo_runs(find_silo_runs(options.campaign_dir), options.campaign_dir);
  }
}

std::map<double, std::vector<std::filesystem::path>> find_silo_runs(
    const std::filesystem::path& dir) {
  std::map<double, std::vector<FoundRun>> found;
  if (std::filesystem::exists(dir / "campaign_spec.json")) {
    const CampaignSpec spec = campaign_spec_from_json(read_json(dir / "campaign_spec.json"));
    for (const CampaignRun& run : campaign_runs(spec, dir)) {
      if (is_silo_run(run.dir)) {
        found[run.orifice].push_back({run.seed, run.dir});
      }
    }
  } else {
    scan(dir, 3, found);
  }
  std::map<double, std::vector<std::filesystem::path>> out;
  for (auto& [orifice, runs] : found) {
    std::stable_sort(runs.begin(), runs.end(),
                     [](const FoundRun& a, const FoundRun& b) { return a.seed < b.seed; });
    for (const FoundRun& r : runs) out[orifice].push_back(r.dir);
  }
  return out;
}

void require_silo_runs(const std::map<double, std::vector<std::filesystem::path>>& runs,
                       const std::filesystem::path& dir) {
  const bool campaign = std::filesystem::exists(dir / "campaign_spec.json");
  if (runs.empty()) {
    throw std::invalid_argument(
        "validate: no anomdiff silo runs (summary.json) under " + dir.string() +
        (campaign ? " (a campaign directory, none of whose runs has finished)"
                  : " (searched 3 levels down)") +
        ", nor LAMMPS runs of decks (config.json, trajectories.lammpstrj, exits.txt)");
  }
  std::string lacking, found;
  for (double orifice : kSiloClaimOrifices) {
    bool present = false;
    for (const auto& [d, dirs] : runs) present = present || std::abs(d - orifice) < 1e-6;
    if (!present) lacking += (lacking.empty() ? "" : ", ") + d_name(orifice);
  }
  if (lacking.empty()) return;
  for (const auto& [d, dirs] : runs) {
    found += (found.empty() ? "" : ", ") + d_name(d) + ": " + std::to_string(dirs.size());
  }
  throw std::invalid_argument("validate: no finished silo runs of the " + lacking +
                              " orifice under " + dir.string() + " (found " + found +
                              "); claims 6-14 need 3.8, 11 and 16 d");
}

CampaignSettings campaign_settings(const std::map<double, std::vector<std::filesystem::path>>& runs,
                                   const std::filesystem::path& dir) {
  CampaignSettings settings;
  settings.source = dir.string();
  int planned = 0;
  if (std::filesystem::exists(dir / "campaign_spec.json")) {
    planned = campaign_spec_from_json(read_json(dir / "campaign_spec.json")).runs;
  }
  for (const auto& [orifice, dirs] : runs) {
    OrificeRuns o;
    o.orifice = orifice;
    o.runs = static_cast<int>(dirs.size());
    o.planned = planned;
    bool first = true;
    for (const std::filesystem::path& run : dirs) {
      const RunInfo info = read_run_info(run);
      const long grains = info.grains;
      const double duration = info.duration;
      o.lammps_runs += info.lammps ? 1 : 0;
      o.grains_min = first ? grains : std::min(o.grains_min, grains);
      o.grains_max = first ? grains : std::max(o.grains_max, grains);
      o.duration_min = first ? duration : std::min(o.duration_min, duration);
      o.duration_max = first ? duration : std::max(o.duration_max, duration);
      first = false;
    }
    settings.orifices.push_back(o);
  }
  return settings;
}

Report run_validation(const ValidationOptions& options) {
  validate(options);
  Report report;
  report.mode = options.full ? "full" : "quick";
  report.commit = options.commit;
  report.provenance = options.provenance;
  if (options.verification) {
    progress(options, "verification: q-Gaussian cases");
    for (Check& check : qgaussian_verification()) report.checks.push_back(std::move(check));
    progress(options, "verification: NLDE solver");
    for (Check& check : nlde_verification()) report.checks.push_back(std::move(check));
    progress(options, "verification: statistics");
    for (Check& check : stats_verification(options.seed)) report.checks.push_back(std::move(check));
    progress(options, "verification: DEM");
    for (Check& check : dem_verification()) report.checks.push_back(std::move(check));
  }
  progress(options, "claims 1-5 (q-Gaussian and NLDE, " + report.mode + " gamma table)");
  report.claims.push_back(claim_gamma_four_thirds_gives_q_three_halves());
  report.claims.push_back(claim_unit_variance_profile());
  report.claims.push_back(claim_printed_solution_solves_nlde());
  const GammaTable gamma_table = nlde_gamma_table(options.full);
  for (Check& check : nlde_gamma_checks(gamma_table)) report.checks.push_back(std::move(check));
  report.claims.push_back(claim_msd_scaling(gamma_table));
  report.claims.push_back(claim_tends_to_gaussian(options.full));
  if (options.silo_claims) {
    std::filesystem::path campaign = options.campaign_dir;
    if (campaign.empty()) {
      campaign = options.out_dir / "campaign";
      CampaignOptions execution;
      execution.jobs = options.jobs;
      execution.quiet = options.quiet;
      execution.provenance = options.provenance;
      const CampaignSpec spec = options.full ? full_campaign_spec() : quick_campaign_spec();
      progress(options, std::string("running the ") + report.mode + " campaign (" +
                            std::to_string(spec.orifices.size()) + " orifices x " +
                            std::to_string(spec.runs) + " runs) into " + campaign.string());
      run_campaign(spec, campaign, execution);
    }
    const auto runs = find_silo_runs(campaign);
    require_silo_runs(runs, campaign);
    report.campaign = campaign_settings(runs, campaign);
    std::vector<OrificeEvidence> evidence;
    for (const OrificeRuns& o : report.campaign.orifices) {
      CampaignSettings one;
      one.orifices = {o};
      progress(options, "analysing " + orifice_name(o.orifice) + " (" + describe(one) + ")...");
      evidence.push_back(analyse_orifice(o.orifice, runs.at(o.orifice)));
    }
    progress(options, "claims 6-14 and figures 1-6");
    std::vector<Claim> silo = silo_claims(evidence, options.out_dir, describe(report.campaign));
    if (!options.sensitivity.empty()) apply_sensitivity(silo, options.sensitivity);
    for (Claim& claim : silo) report.claims.push_back(std::move(claim));
  }
  std::sort(report.claims.begin(), report.claims.end(),
            [](const Claim& a, const Claim& b) { return a.id < b.id; });
  return report;
}

Report run_and_write_report(const ValidationOptions& options) {
  Report report = run_validation(options);
  progress(options, "writing " + (options.out_dir / "report.md").string());
  write_report(report, options.out_dir);
  return report;
}

}  // namespace anomdiff::validation
