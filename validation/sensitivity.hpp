// How each silo verdict depends on the readings of the unclear points of the paper
// (docs/results/sensitivity.md): the claims of a reduced default campaign against the same
// claims on campaigns run with another physical reading (a flat floor, a clamped normal force)
// and under the other readings of the mean flow (validation/cases/window_start_msd.hpp), on the
// same number of runs per orifice, so that only the reading differs.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "validation/claim.hpp"

namespace anomdiff::validation {

struct SensitivityCampaign {
  std::string name;  // "flat floor", "clamped normal force"
  std::filesystem::path dir;
};

struct SensitivityOptions {
  std::filesystem::path default_campaign;
  std::vector<SensitivityCampaign> alternatives;
  int runs = 0;  // runs per orifice taken from each campaign (seed order); 0: the fewest found
  bool quiet = false;
};

// Throws std::invalid_argument naming the field for runs < 0; run_sensitivity calls it first.
void validate(const SensitivityOptions& options);

struct SensitivityRow {
  int id = 0;
  std::string claim;
  std::vector<Verdict> verdicts;  // one per column
  bool flips = false;             // one column holds where another fails (claim 9: see below)
};

struct SensitivityTable {
  int runs = 0;
  std::vector<std::string> columns;   // "default", the alternatives, the mean-flow readings
  std::vector<std::string> settings;  // per column: the campaign's grains, discharge, floor, law
  std::vector<SensitivityRow> rows;   // claims 6-14
};

// Throws std::invalid_argument (exit 2) when a campaign holds no silo runs or an orifice of the
// default campaign is missing from an alternative.
[[nodiscard]] SensitivityTable run_sensitivity(const SensitivityOptions& options);

// sensitivity.md (the table and how to read it) and sensitivity.json, each written whole;
// `provenance` (cli/provenance.hpp), unless null, becomes sensitivity.json's "provenance".
void write_sensitivity(const SensitivityTable& table,
                       const std::filesystem::path& dir,
                       const nlohmann::json& provenance = nullptr);

// Marks the claims that flip in sensitivity.json as kDependsOnReading, the verdict of every
// column added to the reason. Throws std::invalid_argument for a malformed file.
void apply_sensitivity(std::vector<Claim>& claims, const std::filesystem::path& json);

}  // namespace anomdiff::validation
