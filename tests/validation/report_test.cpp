#include "validation/report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace anomdiff::validation {
namespace {

Report sample_report() {
  Report report;
  report.mode = "quick";
  report.checks.push_back(relative_error_check("sec", "a | b", "ref", 1e-12, 1e-10, "basis"));
  Claim claim;
  claim.id = 7;
  claim.claim = "a claim";
  claim.result = "x = 1 +- 0.1";
  claim.verdict = Verdict::kInconclusive;
  claim.reason = "needs the full run";
  report.claims.push_back(claim);
  return report;
}

TEST(RelativeErrorCheck, DecidesOnTheToleranceAndCountsDigits) {
  const Check pass = relative_error_check("s", "n", "r", 1e-12, 1e-10, "b");
  EXPECT_EQ(pass.verdict, Verdict::kHolds);
  EXPECT_NEAR(pass.digits, 12.0, 1e-9);
  const Check fail = relative_error_check("s", "n", "r", 1e-9, 1e-10, "b");
  EXPECT_EQ(fail.verdict, Verdict::kFails);
  const Check exact = relative_error_check("s", "n", "r", 0.0, 1e-10, "b", 11.0);
  EXPECT_EQ(exact.digits, 11.0);
  EXPECT_EQ(relative_error_check("s", "n", "r", std::nan(""), 1.0, "b").verdict, Verdict::kFails);
}

TEST(Report, ClaimsJsonHasTheRequiredKeys) {
  const nlohmann::json json = nlohmann::json::parse(claims_json(sample_report()));
  EXPECT_EQ(json.at("mode"), "quick");
  const nlohmann::json& claims = json.at("claims");
  ASSERT_TRUE(claims.is_array());
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims[0]["id"], 7);
  EXPECT_EQ(claims[0]["claim"], "a claim");
  EXPECT_EQ(claims[0]["result"], "x = 1 +- 0.1");
  EXPECT_EQ(claims[0]["verdict"], "inconclusive");
}

// claims.json says what made it (cli/provenance.hpp's block) when the report carries one.
TEST(Report, ClaimsJsonCarriesTheProvenanceWhenGiven) {
  Report report = sample_report();
  EXPECT_FALSE(nlohmann::json::parse(claims_json(report)).contains("provenance"));
  report.provenance = {{"program", "anomdiff"}, {"command_line", {"anomdiff", "validate"}}};
  const nlohmann::json json = nlohmann::json::parse(claims_json(report));
  EXPECT_EQ(json.at("provenance"), report.provenance);
  EXPECT_EQ(json.at("claims").size(), 1u);
}

// The report says what the silo claims rest on (the old report printed "quick mode: 2 runs of
// 2000 grains" whatever the campaign, and claims.json held no settings).
TEST(Report, ClaimsJsonAndMarkdownHoldTheCampaignSettings) {
  Report report = sample_report();
  report.campaign.source = "/runs";
  report.campaign.orifices.push_back({3.8, 2, 20, 5000, 5000, 50.0, 50.0});
  report.campaign.orifices.push_back({16.0, 20, 20, 5000, 5000, 48.0, 50.0});
  const nlohmann::json json = nlohmann::json::parse(claims_json(report));
  EXPECT_EQ(json.at("mode"), "quick");
  EXPECT_EQ(json.at("campaign").at("source"), "/runs");
  const nlohmann::json& o = json.at("campaign").at("orifices");
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].at("orifice"), 3.8);
  EXPECT_EQ(o[0].at("runs"), 2);
  EXPECT_EQ(o[0].at("planned_runs"), 20);
  EXPECT_EQ(o[0].at("grains_min"), 5000);
  EXPECT_EQ(o[1].at("discharge_time_min"), 48.0);
  EXPECT_EQ(o[1].at("discharge_time_max"), 50.0);
  EXPECT_EQ(describe(report.campaign),
            "3.8 d: 2 runs (of 20 planned) of 5000 grains, 50 tau of discharge; 16 d: 20 runs "
            "(of 20 planned) of 5000 grains, 48-50 tau of discharge");
  EXPECT_NE(to_markdown(report).find(describe(report.campaign)), std::string::npos);
}

TEST(Report, MarkdownEscapesTableCellsAndListsEverything) {
  const std::string md = to_markdown(sample_report());
  EXPECT_NE(md.find("a \\| b"), std::string::npos);
  EXPECT_NE(md.find("| 7 | a claim |"), std::string::npos);
  EXPECT_NE(md.find("**inconclusive**"), std::string::npos);
}

TEST(Report, EmbedsEachFigureOnceWithTheClaimsUsingIt) {
  Report report = sample_report();
  report.claims[0].figures = {"figures/a.png"};
  Claim other = report.claims[0];
  other.id = 9;
  other.figures = {"figures/a.png", "figures/b.png"};
  report.claims.push_back(other);
  const std::string md = to_markdown(report);
  EXPECT_NE(md.find("![claims 7, 9: figures/a.png](figures/a.png)"), std::string::npos);
  EXPECT_NE(md.find("![claims 9: figures/b.png](figures/b.png)"), std::string::npos);
  EXPECT_EQ(md.find("(figures/a.png)"), md.rfind("(figures/a.png)"));  // shown once
}

TEST(Report, WritesAllFilesAndNoTemporaries) {
  const auto dir = std::filesystem::temp_directory_path() / "anomdiff_report_test";
  std::filesystem::remove_all(dir);
  write_report(sample_report(), dir);
  for (const char* name : {"report.md", "claims.json", "checks.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::validation
