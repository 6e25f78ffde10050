// run_campaign's refusals, which happen before any run starts. The real runs (serial, --jobs,
// mpirun, resume) are exercised through the CLI by campaign_jobs_test.sh and
// campaign_mpi_test.sh.
#include "validation/campaign/campaign_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "dem/config_json.hpp"

namespace anomdiff::validation {
namespace {

TEST(RunCampaign, RefusesADirectoryMadeWithOtherSettingsBeforeRunningAnything) {
  const auto dir = std::filesystem::temp_directory_path() / "anomdiff_campaign_refuse";
  std::filesystem::remove_all(dir);
  CampaignSpec s = quick_campaign_spec();
  const std::vector<CampaignRun> runs = campaign_runs(s, dir);
  dem::SiloConfig other = run_config(s, runs[2]);
  other.protocol.discharge_time = 5.0;
  std::filesystem::create_directories(runs[2].dir);
  std::ofstream(runs[2].dir / "config.json") << dem::to_json(other).dump(2);
  try {
    run_campaign(s, dir, CampaignExecution{});
    FAIL() << "ran into a directory made with another discharge time";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("D16/seed0001"), std::string::npos) << what;
    EXPECT_NE(what.find("protocol.discharge_time"), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(runs[0].dir)) << "a run started despite the refusal";
  std::filesystem::remove_all(dir);
}

TEST(RunCampaign, RefusesBadExecutionSettings) {
  const auto dir = std::filesystem::temp_directory_path() / "anomdiff_campaign_bad_exec";
  CampaignExecution e;
  e.jobs = 0;
  EXPECT_THROW(run_campaign(quick_campaign_spec(), dir, e), std::invalid_argument);
  e.jobs = 1;
  e.threads_per_run = 0;
  EXPECT_THROW(run_campaign(quick_campaign_spec(), dir, e), std::invalid_argument);
  EXPECT_THROW(run_campaign_worker(dir, 2, 2, CampaignExecution{}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "runs"));
}

TEST(RunCampaign, JobsFromAnotherProgramThanAnomdiffAreRefused) {
  // This test executable is not anomdiff: starting it K times as "workers" would rerun the
  // tests instead. The refusal comes before any run starts.
  const auto dir = std::filesystem::temp_directory_path() / "anomdiff_campaign_not_anomdiff";
  std::filesystem::remove_all(dir);
  CampaignSpec s = quick_campaign_spec();
  s.runs = 1;
  CampaignExecution e;
  e.jobs = 2;
  EXPECT_THROW(run_campaign(s, dir, e), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "runs"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::validation
