#include "validation/campaign/campaign_spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "dem/config_json.hpp"

namespace anomdiff::validation {
namespace {

std::filesystem::path fresh_dir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(CampaignSpec, FullIsThePapersScale) {
  const CampaignSpec s = full_campaign_spec();
  EXPECT_EQ(s.orifices, (std::vector<double>{3.8, 11.0, 16.0}));
  EXPECT_EQ(s.runs, 20);
  EXPECT_EQ(s.silo.silo.grains, 5000);
  EXPECT_EQ(s.silo.silo.width, 50.0);
  EXPECT_EQ(s.silo.protocol.discharge_time, 50.0);
  EXPECT_EQ(s.silo.output.follow_time, 20.0);  // the longest stationary lag, T_stat / 2
  const dem::SiloConfig paper;                 // the paper's defaults (dem/params.hpp)
  EXPECT_EQ(s.silo.contact.kn, paper.contact.kn);
  EXPECT_EQ(s.silo.integrator.dt, paper.integrator.dt);
  EXPECT_NO_THROW(validate(s));
}

TEST(CampaignSpec, QuickIsExactlyTheAgreedOne) {
  const CampaignSpec s = quick_campaign_spec();
  EXPECT_EQ(s.orifices, (std::vector<double>{3.8, 11.0, 16.0}));
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.base_seed, 1u);
  EXPECT_EQ(s.silo.silo.grains, 2000);
  EXPECT_EQ(s.silo.silo.width, 50.0);
  EXPECT_EQ(s.silo.protocol.discharge_time, 20.0);
  EXPECT_EQ(s.silo.output.sample_dt, 0.01);
  EXPECT_EQ(s.silo.output.window_width, 20.0);
  EXPECT_EQ(s.silo.output.window_height, 20.0);
  EXPECT_LT(s.silo.output.window_centre_y, 0.0);  // < 0: the middle of the settled pile
  EXPECT_EQ(s.silo.output.follow_time, 10.0);     // half the quick run: the longest lag
  // Everything else is the paper's default: the physics and protocol sections are untouched.
  dem::SiloConfig expected;
  expected.silo.grains = 2000;
  expected.protocol.discharge_time = 20.0;
  expected.output.follow_time = 10.0;
  nlohmann::json a = nlohmann::json::parse(dem::config_json_text(s.silo)),
                 b = nlohmann::json::parse(dem::config_json_text(expected));
  a["output"].erase("checkpoint_every");
  b["output"].erase("checkpoint_every");
  EXPECT_EQ(a, b);
}

TEST(CampaignRuns, SeedOrderThenOrificeWithTheirDirectories) {
  const CampaignSpec s = quick_campaign_spec();
  const std::vector<CampaignRun> runs = campaign_runs(s, "/c");
  ASSERT_EQ(runs.size(), 6u);
  const double orifice[6] = {3.8, 11, 16, 3.8, 11, 16};
  for (std::size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(runs[k].orifice, orifice[k]);
    EXPECT_EQ(runs[k].run, static_cast<int>(k / 3));
    EXPECT_EQ(runs[k].seed, 1u + k / 3);
  }
  EXPECT_EQ(runs[0].dir, std::filesystem::path("/c/runs/D3.8/seed0001"));
  EXPECT_EQ(runs[4].dir, std::filesystem::path("/c/runs/D11/seed0002"));
  EXPECT_EQ(run_name(runs[5]), "D16/seed0002");
  const dem::SiloConfig c = run_config(s, runs[4]);
  EXPECT_EQ(c.silo.orifice, 11.0);
  EXPECT_EQ(c.protocol.seed, 2u);
}

TEST(CampaignSpec, RefusesBadSpecsNamingTheField) {
  CampaignSpec s = quick_campaign_spec();
  s.orifices.clear();
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.orifices = {11.0, -1.0};
  try {
    validate(s);
    FAIL() << "a negative orifice was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("orifices[1]"), std::string::npos) << e.what();
  }
  s.orifices = {11.0, 11.0};
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = quick_campaign_spec();
  s.runs = 0;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = quick_campaign_spec();
  s.silo.silo.grains = -3;
  EXPECT_THROW(validate(s), std::invalid_argument);
}

TEST(CampaignSpec, JsonRoundTrip) {
  CampaignSpec s = quick_campaign_spec();
  s.orifices = {4.5, 9.0};
  s.runs = 3;
  s.base_seed = 17;
  s.silo.protocol.max_preparation_time = 7.5;
  const CampaignSpec back = campaign_spec_from_json(to_json(s));
  EXPECT_EQ(back.orifices, s.orifices);
  EXPECT_EQ(back.runs, 3);
  EXPECT_EQ(back.base_seed, 17u);
  EXPECT_EQ(to_json(back), to_json(s));
  EXPECT_THROW(static_cast<void>(campaign_spec_from_json(nlohmann::json{{"runs", 2}})),
               std::invalid_argument);
}

TEST(InspectRun, ClassifiesAndRefusesAMismatchingDirectory) {
  const auto dir = fresh_dir("anomdiff_campaign_inspect");
  const CampaignSpec s = quick_campaign_spec();
  const CampaignRun run = campaign_runs(s, dir)[1];  // D11/seed0001
  EXPECT_EQ(inspect_run(s, run), RunState::kAbsent);
  dem::SiloConfig c = run_config(s, run);
  c.output.checkpoint_every = 0.125;  // does not change any result: not a mismatch
  write(run.dir / "config.json", dem::config_json_text(c));
  EXPECT_EQ(inspect_run(s, run), RunState::kStarted);
  write(run.dir / "checkpoint.prev.bin", "x");
  EXPECT_EQ(inspect_run(s, run), RunState::kInterrupted);
  write(run.dir / "summary.json", "{}");
  for (const char* name : {"trajectories.csv", "trajectories.lammpstrj", "kinetic_energy.csv",
                           "velocity_field.csv", "exits.csv", "surface.csv", "flow_rate.csv"}) {
    write(run.dir / name, "");
  }
  EXPECT_EQ(inspect_run(s, run), RunState::kFinished);
  // Issue 14, item 12: a finished run that lost an output is refused, naming it (it was
  // taken as finished, and validate failed on it later).
  std::filesystem::remove(run.dir / "trajectories.csv");
  try {
    static_cast<void>(inspect_run(s, run));
    FAIL() << "a finished run without trajectories.csv was taken as finished";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lost trajectories.csv"), std::string::npos) << e.what();
  }
  write(run.dir / "trajectories.csv", "");

  c.silo.grains = 1999;
  write(run.dir / "config.json", dem::config_json_text(c));
  try {
    static_cast<void>(inspect_run(s, run));
    FAIL() << "a directory made with 1999 grains was accepted for a 2000-grain spec";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("D11/seed0001"), std::string::npos) << what;
    EXPECT_NE(what.find("silo.grains"), std::string::npos) << what;
    EXPECT_NE(what.find("1999"), std::string::npos) << what;
  }
  write(run.dir / "config.json", "{ not json");
  EXPECT_THROW(static_cast<void>(inspect_run(s, run)), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::validation
