// `anomdiff validate --campaign DIR` refuses a directory without the runs that claims 6-14 need,
// before anything runs, and reads the runs' settings for the report.
#include "validation/validate.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace anomdiff::validation {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("anomdiff_validate_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A run directory with only the summary.json keys that find_silo_runs and campaign_settings read.
void fake_run(const std::filesystem::path& dir, double orifice, int seed, long grains, double t) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "summary.json") << nlohmann::json{
      {"orifice", orifice}, {"seed", seed}, {"grains", grains}, {"simulated_time", t}};
}

std::string refusal(const ValidationOptions& options) {
  try {
    validate(options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ValidateOptions, RefusesACampaignDirectoryWithoutSiloRuns) {
  ValidationOptions options;
  options.campaign_dir = fresh_dir("empty");
  const std::string why = refusal(options);
  EXPECT_NE(why.find("no anomdiff silo runs (summary.json) under"), std::string::npos) << why;
  EXPECT_NE(why.find(options.campaign_dir.string()), std::string::npos) << why;
  EXPECT_EQ(why.find('\n'), std::string::npos);  // one line
  // A foreign directory: files, but no summary.json.
  std::ofstream(options.campaign_dir / "notes.txt") << "not a run\n";
  std::filesystem::create_directories(options.campaign_dir / "a" / "b");
  EXPECT_NE(refusal(options).find("no anomdiff silo runs"), std::string::npos);
  // Without the silo claims there is nothing to refuse.
  options.silo_claims = false;
  EXPECT_EQ(refusal(options), "");
  std::filesystem::remove_all(options.campaign_dir);
}

TEST(ValidateOptions, NamesTheOrificesThatLackRuns) {
  const auto dir = fresh_dir("partial");
  fake_run(dir / "D11" / "s1", 11.0, 1, 5000, 50.0);
  fake_run(dir / "D16" / "s1", 16.0, 1, 5000, 50.0);
  ValidationOptions options;
  options.campaign_dir = dir;
  const std::string why = refusal(options);
  EXPECT_NE(why.find("3.8 d"), std::string::npos) << why;
  EXPECT_NE(why.find("11 d: 1"), std::string::npos) << why;
  fake_run(dir / "D3.8" / "s1", 3.8, 1, 5000, 50.0);
  EXPECT_EQ(refusal(options), "");
  std::filesystem::remove_all(dir);
}

TEST(CampaignSettings, ReadsRunsGrainsAndDurations) {
  const auto dir = fresh_dir("settings");
  fake_run(dir / "a", 3.8, 2, 5000, 50.0);
  fake_run(dir / "b", 3.8, 1, 5000, 40.0);
  fake_run(dir / "c", 11.0, 1, 2000, 20.0);
  const auto runs = find_silo_runs(dir);
  const CampaignSettings s = campaign_settings(runs, dir);
  ASSERT_EQ(s.orifices.size(), 2u);
  EXPECT_EQ(s.source, dir.string());
  EXPECT_EQ(s.orifices[0].runs, 2);
  EXPECT_EQ(s.orifices[0].planned, 0);
  EXPECT_EQ(s.orifices[0].grains_max, 5000);
  EXPECT_EQ(s.orifices[0].duration_min, 40.0);
  EXPECT_EQ(s.orifices[0].duration_max, 50.0);
  EXPECT_EQ(describe(s),
            "3.8 d: 2 runs of 5000 grains, 40-50 tau of discharge; 11 d: 1 run of 2000 grains, "
            "20 tau of discharge");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::validation
