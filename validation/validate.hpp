// `anomdiff validate`: runs the verification cases and the paper's claims and assembles the
// report (validation/report.hpp). The silo claims (6-14) rest on a campaign of silo runs: quick
// mode runs quick_campaign_spec() (validation/campaign/campaign_spec.hpp) into OUT/campaign,
// full mode full_campaign_spec(); an existing campaign directory can be analysed instead.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "validation/report.hpp"

namespace anomdiff::validation {

struct ValidationOptions {
  bool full = false;                   // quick (minutes on two cores) unless set
  unsigned long long seed = 20070524;  // the seed paper's date; fixes every stochastic case
  std::filesystem::path out_dir = "validation-report";
  // Non-empty: analyse the silo runs found there and run no simulation (campaign_dir may be a
  // campaign made by `anomdiff campaign`, or any directory holding `anomdiff silo` output
  // directories, found up to three levels down).
  std::filesystem::path campaign_dir;
  int jobs = 2;              // local processes of the campaign (one per core of the 2-core target)
  bool silo_claims = true;   // false: claims 1-5 and the verification only (tests)
  bool verification = true;  // false: the claims only (re-analysing a campaign)
  bool quiet = false;        // no progress lines ("validate: ...") on stderr
  // Non-empty: sensitivity.json of `anomdiff sensitivity`; the silo claims that flip between
  // readings there become "depends on the reading" (validation/sensitivity.hpp).
  std::filesystem::path sensitivity;
  std::string commit;  // recorded in the report (the CLI passes its build's git commit)
  // claims.json's and the campaign's merged/campaign.json's "provenance" (the CLI passes
  // cli::provenance); null: none.
  nlohmann::json provenance;
};

// The orifices [d] that claims 6-14 are about (the paper's; validation/cases/silo_claims.hpp).
inline constexpr double kSiloClaimOrifices[] = {3.8, 11.0, 16.0};

// Throws anomdiff::InvalidParameter for invalid options, and std::invalid_argument for a
// campaign_dir that is not a directory or (with silo_claims) fails require_silo_runs: checked
// before anything runs.
void validate(const ValidationOptions& options);

// The silo run directories under `dir`, grouped by orifice (summary.json's "orifice"), each
// group in seed order. A campaign directory (campaign_spec.json) lists its finished runs.
// Throws std::invalid_argument for an unreadable campaign_spec.json or summary.json.
[[nodiscard]] std::map<double, std::vector<std::filesystem::path>> find_silo_runs(
    const std::filesystem::path& dir);

// Throws std::invalid_argument, one line, when `runs` (find_silo_runs(dir)) is empty ("no
// anomdiff silo runs (summary.json) under DIR") or lacks one of kSiloClaimOrifices (naming the
// missing ones and what was found).
void require_silo_runs(const std::map<double, std::vector<std::filesystem::path>>& runs,
                       const std::filesystem::path& dir);

// What the runs are (each run's summary.json: grains, simulated_time; campaign_spec.json: runs
// planned per orifice), for the report. Throws std::invalid_argument for an unreadable file.
[[nodiscard]] CampaignSettings campaign_settings(
    const std::map<double, std::vector<std::filesystem::path>>& runs,
    const std::filesystem::path& dir);

// Everything, returned as a Report (figures already written under options.out_dir).
[[nodiscard]] Report run_validation(const ValidationOptions& options);

// run_validation, then write_report into options.out_dir: the whole `anomdiff validate`. (Named
// so that `validate` means only what it means everywhere else: checking an options struct.)
Report run_and_write_report(const ValidationOptions& options);

}  // namespace anomdiff::validation
