#include "validation/validate.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "nlde/errors.hpp"
#include "validation/campaign/campaign.hpp"
#include "validation/cases/dem_verification.hpp"
#include "validation/cases/nlde_claims_cases.hpp"
#include "validation/cases/nlde_printed_solution_case.hpp"
#include "validation/cases/nlde_verification.hpp"
#include "validation/cases/qgaussian_cases.hpp"
#include "validation/cases/silo_claims.hpp"
#include "validation/cases/stats_verification.hpp"

namespace anomdiff::validation {

namespace {

struct FoundRun {
  std::uint64_t seed = 0;
  std::filesystem::path dir;
};

void scan(const std::filesystem::path& dir,
          int depth,
          std::map<double, std::vector<FoundRun>>& out) {
  if (std::filesystem::exists(dir / "summary.json")) {
    std::ifstream in(dir / "summary.json");
    try {
      const nlohmann::json s = nlohmann::json::parse(in);
      out[s.at("orifice").get<double>()].push_back({s.at("seed").get<std::uint64_t>(), dir});
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument((dir / "summary.json").string() + ": no orifice/seed (" +
                                  e.what() + ")");
    }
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

}  // namespace

void validate_options(const ValidationOptions& options) {
  if (options.jobs < 1) {
    throw InvalidParameter("validate", "jobs", options.jobs, "must be >= 1");
  }
  if (options.out_dir.empty()) {
    throw InvalidParameter("validate", "out_dir", 0.0, "must name a directory");
  }
  if (!options.campaign_dir.empty() && !std::filesystem::is_directory(options.campaign_dir)) {
    throw std::invalid_argument("validate: --campaign " + options.campaign_dir.string() +
                                " is not a directory");
  }
}

std::map<double, std::vector<std::filesystem::path>> find_silo_runs(
    const std::filesystem::path& dir) {
  std::map<double, std::vector<FoundRun>> found;
  if (std::filesystem::exists(dir / "campaign_spec.json")) {
    std::ifstream in(dir / "campaign_spec.json");
    const CampaignSpec spec = campaign_spec_from_json(nlohmann::json::parse(in));
    for (const CampaignRun& run : campaign_runs(spec, dir)) {
      if (std::filesystem::exists(run.dir / "summary.json")) {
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

Report run_validation(const ValidationOptions& options) {
  validate_options(options);
  Report report;
  report.mode = options.full ? "full" : "quick";
  if (options.verification) {
    for (Check& check : qgaussian_verification()) report.checks.push_back(std::move(check));
    for (Check& check : nlde_verification()) report.checks.push_back(std::move(check));
    for (Check& check : stats_verification(options.seed)) report.checks.push_back(std::move(check));
    for (Check& check : dem_verification()) report.checks.push_back(std::move(check));
  }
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
      CampaignExecution execution;
      execution.jobs = options.jobs;
      run_campaign(options.full ? full_campaign_spec() : quick_campaign_spec(), campaign,
                   execution);
    }
    std::vector<OrificeEvidence> evidence;
    for (const auto& [orifice, dirs] : find_silo_runs(campaign)) {
      evidence.push_back(analyse_orifice(orifice, dirs));
    }
    for (Claim& claim : silo_claims(evidence, options.out_dir, options.full)) {
      report.claims.push_back(std::move(claim));
    }
  }
  std::sort(report.claims.begin(), report.claims.end(),
            [](const Claim& a, const Claim& b) { return a.id < b.id; });
  return report;
}

Report validate(const ValidationOptions& options) {
  Report report = run_validation(options);
  write_report(report, options.out_dir);
  return report;
}

}  // namespace anomdiff::validation
