// The sensitivity table (validation/sensitivity.hpp): written whole, read back by validate,
// where a flipping claim becomes "depends on the reading" and a robust one keeps its verdict
// with the table's verdicts in its reason; a malformed file and an empty campaign are refused.
#include "validation/sensitivity.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "validation/cases/silo_readings.hpp"

namespace anomdiff::validation {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / (std::string("anomdiff_sens_") + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

SensitivityTable table() {
  SensitivityTable t;
  t.runs = 2;
  t.columns = {"default", "flat floor", "mean flow: window mean velocity"};
  t.settings = {"5000 grains", "5000 grains, uniform floor", "default runs"};
  SensitivityRow robust{
      7, "claim seven", {Verdict::kHolds, Verdict::kInconclusive, Verdict::kHolds}, false};
  SensitivityRow flip{8, "claim eight", {Verdict::kHolds, Verdict::kFails, Verdict::kHolds}, true};
  t.rows = {robust, flip};
  return t;
}

TEST(Sensitivity, AFlippingClaimDependsOnTheReadingARobustOneKeepsItsVerdict) {
  const fs::path dir = temp_dir("apply");
  write_sensitivity(table(), dir);
  ASSERT_TRUE(fs::exists(dir / "sensitivity.md"));
  std::ifstream md(dir / "sensitivity.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| 8 | holds | fails | holds | **yes** |"), std::string::npos) << text;
  std::vector<Claim> claims(2);
  claims[0].id = 7;
  claims[0].verdict = Verdict::kHolds;
  claims[1].id = 8;
  claims[1].verdict = Verdict::kHolds;
  apply_sensitivity(claims, dir / "sensitivity.json");
  EXPECT_EQ(claims[0].verdict, Verdict::kHolds);
  EXPECT_NE(claims[0].reason.find("flat floor: inconclusive"), std::string::npos);
  EXPECT_EQ(claims[1].verdict, Verdict::kDependsOnReading);
  EXPECT_NE(claims[1].reason.find("flat floor: fails"), std::string::npos) << claims[1].reason;
  fs::remove_all(dir);
}

TEST(Sensitivity, TheJsonCarriesTheProvenanceAndStillApplies) {
  const fs::path dir = temp_dir("provenance");
  const nlohmann::json provenance = {{"program", "anomdiff"}, {"version", "0.1.0"}};
  write_sensitivity(table(), dir, provenance);
  std::ifstream in(dir / "sensitivity.json");
  EXPECT_EQ(nlohmann::json::parse(in).at("provenance"), provenance);
  std::vector<Claim> claims(1);
  claims[0].id = 8;
  claims[0].verdict = Verdict::kHolds;
  apply_sensitivity(claims, dir / "sensitivity.json");  // the extra key is no malformation
  EXPECT_EQ(claims[0].verdict, Verdict::kDependsOnReading);
  fs::remove_all(dir);
}

TEST(Sensitivity, MalformedFilesAndEmptyCampaignsAreRefused) {
  const fs::path dir = temp_dir("refuse");
  std::ofstream(dir / "bad.json") << "{\"claims\": 3}";
  std::vector<Claim> claims(1);
  EXPECT_THROW(apply_sensitivity(claims, dir / "bad.json"), std::invalid_argument);
  EXPECT_THROW(apply_sensitivity(claims, dir / "missing.json"), std::invalid_argument);
  SensitivityOptions options;
  options.default_campaign = dir;  // holds no run
  try {
    (void)run_sensitivity(options);
    ADD_FAILURE() << "an empty campaign was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no anomdiff silo runs"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Sensitivity, OnlyAHoldAgainstAFailIsAConflict) {
  const Verdict holds_fails[] = {Verdict::kHolds, Verdict::kFails};
  const Verdict holds_open[] = {Verdict::kHolds, Verdict::kInconclusive};
  const Verdict all_fail[] = {Verdict::kFails, Verdict::kFails};
  EXPECT_TRUE(decided_verdicts_conflict(holds_fails));
  EXPECT_FALSE(decided_verdicts_conflict(holds_open));
  EXPECT_FALSE(decided_verdicts_conflict(all_fail));
}

TEST(SensitivityOptions, ValidateRefusesNegativeRuns) {
  SensitivityOptions o;
  EXPECT_NO_THROW(validate(o));
  o.runs = -1;
  EXPECT_THROW(validate(o), std::invalid_argument);
}

}  // namespace
}  // namespace anomdiff::validation
