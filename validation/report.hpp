// The V&V report: verification checks and the paper's claims, written as Markdown
// (report.md) and JSON (claims.json, checks.json) into one directory, each file atomically.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "validation/check.hpp"
#include "validation/claim.hpp"

namespace anomdiff::validation {

struct Report {
  std::string title = "anomdiff verification and validation report";
  std::string mode;  // "quick" or "full"
  std::vector<Check> checks;
  std::vector<Claim> claims;
};

[[nodiscard]] std::string to_markdown(const Report& report);
// claims.json: an array with one object per claim, keys id, claim, result, verdict, reason,
// figures.
[[nodiscard]] std::string claims_json(const Report& report);
[[nodiscard]] std::string checks_json(const Report& report);

// Writes report.md, claims.json and checks.json into `directory` (created if missing).
void write_report(const Report& report, const std::filesystem::path& directory);

}  // namespace anomdiff::validation
