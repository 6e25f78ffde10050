// run_campaign's refusals, which happen before any run starts, and a forked worker's failure.
// The real runs (serial, --jobs, mpirun, resume) are exercised through the CLI by
// campaign_jobs_test.sh and campaign_mpi_test.sh.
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
  std::ofstream(runs[2].dir / "config.json") << dem::config_json_text(other);
  try {
    run_campaign(s, dir, CampaignOptions{});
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
  CampaignOptions e;
  e.jobs = 0;
  EXPECT_THROW(run_campaign(quick_campaign_spec(), dir, e), std::invalid_argument);
  e.jobs = 1;
  e.threads_per_run = 0;
  EXPECT_THROW(run_campaign(quick_campaign_spec(), dir, e), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "runs"));
}

TEST(RunCampaign, JobsRunInAnyProgramAndReportAWorkersFailureWithItsKind) {
  // Workers are forks of the calling process (this test executable is not anomdiff). A run
  // whose prepared pile is damaged fails in its worker: the parent rethrows that as invalid
  // input, naming the worker and the worker's own message.
  const auto dir = std::filesystem::temp_directory_path() / "anomdiff_campaign_forked";
  std::filesystem::remove_all(dir);
  CampaignSpec s = quick_campaign_spec();
  s.runs = 2;
  s.orifices = {11.0};
  std::filesystem::create_directories(dir / "piles");
  for (const char* pile : {"seed0001.pile", "seed0002.pile"}) {
    std::ofstream(dir / "piles" / pile) << "not a pile";
  }
  CampaignOptions e;
  e.jobs = 2;
  try {
    run_campaign(s, dir, e);
    FAIL() << "ran from a damaged pile";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("campaign: worker 0/2 failed: "), std::string::npos) << what;
    EXPECT_NE(what.find("seed0001.pile: missing, truncated, corrupted"), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}

TEST(CampaignOptions, ValidateNamesTheField) {
  CampaignOptions o;
  EXPECT_NO_THROW(validate(o));
  o.jobs = 0;
  try {
    validate(o);
    ADD_FAILURE() << "jobs = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("CampaignOptions.jobs"), std::string::npos) << e.what();
  }
  o = CampaignOptions{};
  o.threads_per_run = 0;
  EXPECT_THROW(validate(o), std::invalid_argument);
}

}  // namespace
}  // namespace anomdiff::validation
