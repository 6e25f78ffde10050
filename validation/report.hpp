// The V&V report: verification checks and the paper's claims, written as Markdown
// (report.md) and JSON (claims.json, checks.json) into one directory, each file atomically.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "validation/check.hpp"
#include "validation/claim.hpp"

namespace anomdiff::validation {

// The silo runs of one orifice that claims 6-14 rest on, as found on disk (summary.json).
struct OrificeRuns {
  double orifice = 0.0;  // [d]
  int runs = 0;          // finished runs analysed
  int planned = 0;       // runs per orifice in campaign_spec.json; 0: not a campaign directory
  long grains_min = 0, grains_max = 0;            // summary.json "grains"
  double duration_min = 0.0, duration_max = 0.0;  // "simulated_time" after the opening [tau]
  int lammps_runs = 0;  // of `runs`, those made by LAMMPS (validation/cases/lammps_run_data.hpp)
};

struct CampaignSettings {
  std::string source;  // the directory the runs were read from
  std::vector<OrificeRuns> orifices;
};

// "3.8 d: 2 runs (of 20 planned) of 5000 grains, 50 tau of discharge; 11 d: ..." (ranges where
// runs differ); empty for no orifices.
[[nodiscard]] std::string describe(const CampaignSettings& settings);

struct Report {
  std::string title = "anomdiff verification and validation report";
  std::string mode;           // "quick" or "full"
  std::string commit;         // the code that produced it (git, at configure time), or ""
  CampaignSettings campaign;  // the silo runs behind claims 6-14 (none: not analysed)
  std::vector<Check> checks;
  std::vector<Claim> claims;
  nlohmann::json provenance;  // claims.json's "provenance" (cli/provenance.hpp); null: none
};

[[nodiscard]] std::string to_markdown(const Report& report);
// claims.json: an object {"mode", "commit", "campaign": {"source", "orifices": [{"orifice", "runs",
// "planned_runs", "grains_min", "grains_max", "discharge_time_min", "discharge_time_max"}]},
// "claims": [one object per claim, keys id, claim, result, verdict, reason, figures],
// "provenance" (when the report has one)}.
[[nodiscard]] std::string claims_json(const Report& report);
[[nodiscard]] std::string checks_json(const Report& report);

// Writes report.md, claims.json and checks.json into `directory` (created if missing).
void write_report(const Report& report, const std::filesystem::path& directory);

}  // namespace anomdiff::validation
