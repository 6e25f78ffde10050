// `anomdiff validate`: runs the verification cases and the paper's claims and assembles the
// report (validation/report.hpp). The silo claims (6-14) rest on a campaign of silo runs: quick
// mode runs quick_campaign_spec() (validation/campaign/campaign_spec.hpp) into OUT/campaign,
// full mode full_campaign_spec(); an existing campaign directory can be analysed instead.
#pragma once

#include <filesystem>
#include <map>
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
};

// Throws anomdiff::InvalidParameter for invalid options.
void validate_options(const ValidationOptions& options);

// The silo run directories under `dir`, grouped by orifice (summary.json's "orifice"), each
// group in seed order. A campaign directory (campaign_spec.json) lists its finished runs.
[[nodiscard]] std::map<double, std::vector<std::filesystem::path>> find_silo_runs(
    const std::filesystem::path& dir);

// Everything, returned as a Report (figures already written under options.out_dir).
[[nodiscard]] Report run_validation(const ValidationOptions& options);

// run_validation, then write_report into options.out_dir.
Report validate(const ValidationOptions& options);

}  // namespace anomdiff::validation
