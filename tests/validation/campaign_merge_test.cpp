// The merge of synthetic run directories: figures per run in seed order, the flow rate's mean
// and standard error over runs, the sample-weighted velocity field, and a result that is
// whole or absent. The values are small integers and halves, so the expected results below
// are exact in binary floating point and compared with ==.
#include "validation/campaign/campaign_merge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dem/config_json.hpp"
#include "dem/velocity_field_average.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::validation {
namespace {

// The merged CSV is written with %.10g: half a unit in the 10th significant digit, relative.
constexpr double kCsvRounding = 5e-10;

void write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CampaignSpec small_spec() {
  CampaignSpec s = quick_campaign_spec();
  s.orifices = {4.0, 8.0};
  s.runs = 3;
  s.base_seed = 5;
  return s;
}

// A finished run: config.json, summary.json and a 2-window, 2-cell velocity field whose
// values depend on (orifice, run) so that the averages below are known.
void fake_run(const CampaignSpec& s, const CampaignRun& run, double rate) {
  write(run.dir / "config.json", dem::config_json_text(run_config(s, run)));
  nlohmann::json sum = {{"seed", run.seed},
                        {"orifice", run.orifice},
                        {"discharged", 10 * (run.run + 1)},
                        {"flow_rate", rate},
                        {"flow_rate_err", 0.5},
                        {"flow_rate_window", {5.0, 20.0}},
                        {"simulated_time", 20.0},
                        {"preparation_time", 100.0 + run.run},
                        {"settled", run.run != 1},
                        {"ke_per_grain_at_opening", 1e-6},
                        {"first_exit", 1.5},
                        {"longest_gap_between_exits", 0.25 * (run.run + 1)}};
  write(run.dir / "summary.json", sum.dump(2));
  // Cell (-1, 1): vy = -(run + 1) with run + 1 samples; cell (1, 1): present in run 0 only.
  std::string field = std::string(dem::kVelocityFieldHeader) + "\n";
  for (int w = 0; w < 2; ++w) {
    char line[160];
    std::snprintf(line, sizeof line, "%d,%d,%d,-1,1,%d,%d\n", w, 2 * w, 2 * w + 2, -(run.run + 1),
                  run.run + 1);
    field += line;
    if (run.run == 0) {
      std::snprintf(line, sizeof line, "%d,%d,%d,1,1,0.5,2\n", w, 2 * w, 2 * w + 2);
      field += line;
    }
  }
  write(run.dir / "velocity_field.csv", field);
}

std::filesystem::path fake_campaign(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  const CampaignSpec s = small_spec();
  for (const CampaignRun& run : campaign_runs(s, dir)) {
    fake_run(s, run, run.orifice + 2.0 * run.run);  // rates o, o + 2, o + 4
  }
  return dir;
}

TEST(MeanAndError, IsTheStandardErrorOfTheMean) {
  const MeanError m = mean_and_error({10.0, 12.0, 14.0});
  EXPECT_EQ(m.n, 3);
  EXPECT_EQ(m.mean, 12.0);
  EXPECT_DOUBLE_EQ(m.error, 2.0 / std::sqrt(3.0));  // sd 2 over sqrt(3); rounding only
  EXPECT_EQ(mean_and_error({7.0}).error, 0.0);
}

TEST(MergeCampaign, ListsRunsInSeedOrderWithFlowRateStatistics) {
  const auto dir = fake_campaign("anomdiff_campaign_merge");
  const nlohmann::json c = merge_campaign(small_spec(), dir);
  ASSERT_EQ(c["runs"].size(), 6u);
  EXPECT_EQ(c["runs"][0]["name"], "D4/seed0005");
  EXPECT_EQ(c["runs"][1]["name"], "D8/seed0005");
  EXPECT_EQ(c["runs"][5]["name"], "D8/seed0007");
  EXPECT_EQ(c["runs"][5]["dir"], "runs/D8/seed0007");
  EXPECT_EQ(c["runs"][3]["flow_rate"], 10.0);  // D8, run 1: 8 + 2
  ASSERT_EQ(c["orifices"].size(), 2u);
  const nlohmann::json& d8 = c["orifices"][1];
  EXPECT_EQ(d8["orifice"], 8.0);
  EXPECT_EQ(d8["runs"], 3);
  EXPECT_EQ(d8["flow_rate_mean"], 10.0);
  EXPECT_DOUBLE_EQ(d8["flow_rate_sem"].get<double>(), 2.0 / std::sqrt(3.0));
  EXPECT_EQ(d8["settled_runs"], 2);
  EXPECT_EQ(d8["longest_gap_between_exits"], 0.75);
  nlohmann::json spec = to_json(small_spec());
  spec["silo"]["output"].erase("checkpoint_every");  // changes no result: not in campaign.json
  EXPECT_EQ(c["spec"], spec);
  EXPECT_TRUE(std::filesystem::exists(dir / "merged" / "campaign.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "merged.partial"));

  const std::string csv = slurp(dir / "merged" / "flow_rates.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "orifice,run,seed,flow_rate,flow_rate_err,discharged,preparation_time,settled");
  EXPECT_NE(csv.find("\n8,2,7,12,0.5,30,102,1\n"), std::string::npos) << csv;
  std::filesystem::remove_all(dir);
}

TEST(MergeCampaign, AveragesTheVelocityFieldWeightedBySamples) {
  const auto dir = fake_campaign("anomdiff_campaign_merge_field");
  merge_campaign(small_spec(), dir);
  const std::vector<dem::VelocityFieldRow> rows =
      dem::read_velocity_field(dir / "merged" / "D4_velocity_field.csv");
  ASSERT_EQ(rows.size(), 4u);  // 2 windows x 2 cells
  // Cell (-1, 1): sum_r vy_r n_r / sum_r n_r = (-1 - 4 - 9) / (1 + 2 + 3) = -14/6.
  EXPECT_EQ(rows[0].x, -1.0);
  EXPECT_EQ(rows[0].samples, 6);
  EXPECT_LE(testing::relative_error(rows[0].vy, -14.0 / 6.0), kCsvRounding);
  // Cell (1, 1): only run 0 had it; the others count as 0 samples.
  EXPECT_EQ(rows[1].x, 1.0);
  EXPECT_EQ(rows[1].samples, 2);
  EXPECT_EQ(rows[1].vy, 0.5);
  EXPECT_EQ(rows[2].window, 1);
  EXPECT_EQ(rows[2].t_start, 2.0);
  EXPECT_EQ(rows[2].t_end, 4.0);
  std::filesystem::remove_all(dir);
}

TEST(MergeCampaign, IsByteIdenticalWhenRepeated) {
  const auto dir = fake_campaign("anomdiff_campaign_merge_repeat");
  merge_campaign(small_spec(), dir);
  const std::string json = slurp(dir / "merged" / "campaign.json");
  const std::string field = slurp(dir / "merged" / "D8_velocity_field.csv");
  merge_campaign(small_spec(), dir);
  EXPECT_EQ(slurp(dir / "merged" / "campaign.json"), json);
  EXPECT_EQ(slurp(dir / "merged" / "D8_velocity_field.csv"), field);
  std::filesystem::remove_all(dir);
}

TEST(MergeCampaign, RecordsTheProvenanceApartFromTheResults) {
  // The block of the invocation that merged (cli/provenance.hpp) is one more key: a merge by
  // another command line or build changes it and nothing else.
  const auto dir = fake_campaign("anomdiff_campaign_merge_provenance");
  const nlohmann::json plain = merge_campaign(small_spec(), dir);
  EXPECT_FALSE(plain.contains("provenance"));
  const nlohmann::json provenance = {{"program", "anomdiff"},
                                     {"command_line", {"anomdiff", "campaign", "--jobs", "2"}}};
  nlohmann::json with = merge_campaign(small_spec(), dir, provenance);
  EXPECT_EQ(with["provenance"], provenance);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "merged" / "campaign.json"))["provenance"],
            provenance);
  with.erase("provenance");
  EXPECT_EQ(with, plain);
  std::filesystem::remove_all(dir);
}

TEST(MergeCampaign, RefusesAnUnfinishedRunAndLeavesNoPartialResult) {
  const auto dir = fake_campaign("anomdiff_campaign_merge_unfinished");
  std::filesystem::remove(dir / "runs" / "D8" / "seed0006" / "summary.json");
  try {
    merge_campaign(small_spec(), dir);
    FAIL() << "merged a campaign with an unfinished run";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("D8/seed0006"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "merged"));
  std::filesystem::remove_all(dir);
}

TEST(AverageVelocityFields, RefusesWindowsThatDoNotLineUp) {
  dem::VelocityFieldRow a{0, 0.0, 2.0, 1.0, 1.0, -1.0, 3};
  dem::VelocityFieldRow b{0, 0.0, 1.0, 1.0, 1.0, -1.0, 3};  // a 1-tau window in the other run
  const std::vector<std::vector<dem::VelocityFieldRow>> runs = {{a}, {b}};
  EXPECT_THROW(static_cast<void>(dem::average_velocity_fields(runs)), std::invalid_argument);
}

TEST(ReadVelocityField, NamesTheFileAndLineOfABadRow) {
  const auto file = std::filesystem::temp_directory_path() / "anomdiff_bad_field.csv";
  write(file, std::string(dem::kVelocityFieldHeader) + "\n0,0,2,1,1,-1,3\n0,0,2,1,x,-1,3\n");
  try {
    static_cast<void>(dem::read_velocity_field(file));
    FAIL() << "a malformed row was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("anomdiff_bad_field.csv:3"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(file);
}

TEST(EvolutionWindows, SpreadsPanelsFromTheFirstToTheLastWindow) {
  std::vector<dem::VelocityFieldRow> rows;
  for (long w = 0; w < 25; ++w) rows.push_back({w, 2.0 * w, 2.0 * w + 2, 0, 0, 0, 1});
  EXPECT_EQ(dem::evolution_windows(rows, 6), (std::vector<long>{0, 5, 10, 14, 19, 24}));
  EXPECT_EQ(dem::evolution_windows(std::span(rows).first(3), 6), (std::vector<long>{0, 1, 2}));
}

}  // namespace
}  // namespace anomdiff::validation
