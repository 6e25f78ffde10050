// Prepared piles (dem/run_silo.hpp prepare_pile, RunSiloOptions::from_pile): the preparation
// does not depend on the orifice, so a run from one pile gives files byte-identical to a
// direct run with the same seed, for two orifices; a pile prepared with other settings is
// refused naming the setting, and nothing is written. Also: exits.csv agrees with the summary,
// and the summary's mean sample displacement agrees with one recomputed from
// trajectories.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/detail/json_forms.hpp"  // the summary as a JSON object
#include "dem/flow_intermittency.hpp"
#include "dem/pile.hpp"
#include "dem/run_silo.hpp"

namespace anomdiff::dem {
namespace {

namespace fs = std::filesystem;

SiloConfig small_silo(double orifice) {
  SiloConfig c;
  c.silo.grains = 100;
  c.silo.width = 20.0;  // room for the shared orifices 3.8 and 11 d (dem/floor.hpp)
  c.silo.orifice = orifice;
  c.protocol.seed = 7;
  c.protocol.settle_ke_per_grain = 1e-3;  // settles within the cap: the settled path runs
  c.protocol.max_preparation_time = 40.0;
  c.protocol.discharge_time = 3.0;
  c.output.sample_dt = 0.02;
  c.output.png = false;
  c.output.quiet = true;
  return c;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class PileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("anomdiff_pile_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const char* const kFiles[] = {
    "trajectories.csv", "trajectories.lammpstrj", "exits.csv",    "velocity_field.csv",
    "flow_rate.csv",    "kinetic_energy.csv",     "summary.json", "config.json",
    "surface.csv"};

TEST_F(PileTest, RunsFromOnePileEqualDirectRunsForTwoOrifices) {
  const fs::path pile = dir_ / "seed7.pile";
  const PileSummary info = prepare_pile(small_silo(3.8), pile);  // prepared "for" D = 3.8
  std::printf("pile: %s\n", to_json(info).dump().c_str());
  ASSERT_TRUE(info.settled) << "the settled path should be exercised";
  for (double orifice : {3.8, 11.0}) {
    const SiloConfig c = small_silo(orifice);
    const fs::path direct = dir_ / ("direct_" + std::to_string(orifice));
    const fs::path from = dir_ / ("pile_" + std::to_string(orifice));
    const RunSiloResult a = run_silo(c, {direct, false, {}});
    const RunSiloResult b = run_silo(c, {from, false, pile});
    ASSERT_TRUE(a.completed && b.completed);
    EXPECT_GT(a.summary.discharged, 0) << "D = " << orifice;
    for (const char* f : kFiles) {
      EXPECT_EQ(slurp(direct / f), slurp(from / f)) << f << " differs, D = " << orifice;
    }
    EXPECT_EQ(a.summary.preparation_time, info.preparation_time);

    // exits.csv: one row per discharged grain, in order, the first at first_exit.
    const std::vector<double> exits = read_exit_times(direct / "exits.csv");
    EXPECT_EQ(static_cast<long>(exits.size()), a.summary.discharged);
    ASSERT_FALSE(exits.empty());
    constexpr double kPrinted = 1e-9;  // exits.csv holds %.10g of t < 10
    EXPECT_NEAR(exits.front(), a.summary.first_exit, kPrinted);

    // The mean displacement between consecutive samples, recomputed from trajectories.csv.
    std::ifstream in(direct / "trajectories.csv");
    std::string line;
    std::getline(in, line);
    std::map<double, std::map<long, std::pair<double, double>>> frames;
    while (std::getline(in, line)) {
      long id;
      double t, x, y;
      ASSERT_EQ(std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf", &id, &t, &x, &y), 4);
      frames[t][id] = {x, y};
    }
    const double T = c.protocol.discharge_time, t_stat = 0.25 * T;
    double sum = 0.0;
    long pairs = 0;
    for (auto it = std::next(frames.begin()); it != frames.end(); ++it) {
      if (it->first < t_stat - 1e-9) continue;
      const auto& prev = std::prev(it)->second;
      for (const auto& [id, r] : it->second) {
        const auto p = prev.find(id);
        if (p == prev.end()) continue;
        sum += std::hypot(r.first - p->second.first, r.second - p->second.second);
        ++pairs;
      }
    }
    const SampleDisplacement& d = a.summary.sample_displacement;
    EXPECT_EQ(d.pairs_stationary, pairs);
    ASSERT_GT(pairs, 0);
    // Positions printed with 10 digits (|x| < 20: 1e-8 d each): the mean of |dr| ~ 1e-2 d
    // agrees to ~2e-8 / 1e-2.
    constexpr double kPrintedRelative = 1e-5;
    EXPECT_NEAR(d.mean_stationary / (sum / pairs), 1.0, kPrintedRelative);
  }
}

struct Row {
  long id;
  double t, x, y;
};

std::vector<Row> read_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r{};
    if (std::sscanf(line.c_str(), "%ld,%lf,%lf,%lf", &r.id, &r.t, &r.x, &r.y) != 4) {
      throw std::runtime_error(csv.string() + ": bad row " + line);
    }
    rows.push_back(r);
  }
  return rows;
}

// follow_time: the window's rows are unchanged, and every extra row is a grain that was inside
// the window at most follow_time earlier (the survivor-bias fix, docs/dem_output_format.md).
TEST_F(PileTest, FollowedGrainsAreWrittenBeyondTheWindowForFollowTime) {
  const fs::path pile = dir_ / "seed7.pile";
  SiloConfig c = small_silo(11.0);
  c.output.window_height = 3.0;  // a grain crosses it within the 3 tau: the following shows
  c.output.window_width = 8.0;
  (void)prepare_pile(c, pile);
  const RunSiloResult plain = run_silo(c, {dir_ / "plain", false, pile});
  constexpr double kFollow = 1.0;
  c.output.follow_time = kFollow;
  const RunSiloResult followed = run_silo(c, {dir_ / "followed", false, pile});
  ASSERT_TRUE(plain.completed && followed.completed);
  const nlohmann::json w = to_json(followed.summary).at("trajectory_window");
  EXPECT_EQ(w.at("follow_time").get<double>(), kFollow);
  nlohmann::json plain_window = w;
  plain_window["follow_time"] = 0.0;
  EXPECT_EQ(to_json(plain.summary).at("trajectory_window"), plain_window);
  const double x0 = w.at("x0"), x1 = w.at("x1"), y0 = w.at("y0"), y1 = w.at("y1");
  auto inside = [&](const Row& r) { return r.x >= x0 && r.x < x1 && r.y >= y0 && r.y < y1; };

  const std::vector<Row> a = read_rows(dir_ / "plain" / "trajectories.csv");
  const std::vector<Row> b = read_rows(dir_ / "followed" / "trajectories.csv");
  std::vector<Row> b_inside;
  for (const Row& r : b) {
    if (inside(r)) b_inside.push_back(r);
  }
  ASSERT_EQ(a.size(), b_inside.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(inside(a[i]));
    EXPECT_EQ(a[i].id, b_inside[i].id);
    EXPECT_EQ(a[i].t, b_inside[i].t);
  }
  std::map<long, double> last_inside;
  long extra = 0;
  constexpr double kPrinted = 1e-9;  // t printed with 10 digits, t < 10
  for (const Row& r : b) {
    if (inside(r)) {
      last_inside[r.id] = r.t;
      continue;
    }
    ++extra;
    const auto it = last_inside.find(r.id);
    ASSERT_NE(it, last_inside.end()) << "grain " << r.id << " at t = " << r.t;
    EXPECT_LE(r.t - it->second, kFollow + kPrinted) << "grain " << r.id;
  }
  EXPECT_GT(extra, 0) << "no grain left the window: the test shows nothing";
}

TEST_F(PileTest, APileWithOtherSettingsIsRefusedNamingTheSetting) {
  const fs::path pile = dir_ / "p.pile";
  SiloConfig base = small_silo(3.8);
  base.protocol.max_preparation_time = 1.0;  // only the settings matter here
  (void)prepare_pile(base, pile);
  auto refusal = [&](const SiloConfig& c) {
    const fs::path out = dir_ / "refused";
    std::string what;
    try {
      (void)run_silo(c, {out, false, pile});
    } catch (const std::invalid_argument& e) {
      what = e.what();
    }
    EXPECT_FALSE(fs::exists(out)) << "a refused run must write nothing";
    return what;
  };
  auto other_orifice = [&] {
    SiloConfig c = base;
    c.silo.orifice = 11.0;  // shares the closed floor with 3.8
    c.protocol.discharge_time = 0.1;
    return c;
  };
  SiloConfig c = other_orifice();
  c.silo.grains = 140;
  EXPECT_NE(refusal(c).find("silo.grains (pile: 100, run: 140)"), std::string::npos) << refusal(c);
  c = other_orifice();
  c.silo.width = 22.0;
  EXPECT_NE(refusal(c).find("silo.width"), std::string::npos);
  c = other_orifice();
  c.protocol.seed = 8;
  EXPECT_NE(refusal(c).find("protocol.seed"), std::string::npos);
  c = other_orifice();
  c.contact.mu = 0.4;
  EXPECT_NE(refusal(c).find("contact.mu"), std::string::npos);
  c = other_orifice();
  c.integrator.dt = 1e-4;
  EXPECT_NE(refusal(c).find("integrator.dt"), std::string::npos);
  c = other_orifice();
  c.protocol.max_preparation_time = 2.0;
  EXPECT_NE(refusal(c).find("protocol.max_preparation_time"), std::string::npos);
  c = other_orifice();
  c.silo.orifice = 6.0;  // not shared: its floor is laid from its own edges
  EXPECT_NE(refusal(c).find("silo.closed_floor (pile: \"shared\", run: \"orifice 6\")"),
            std::string::npos)
      << refusal(c);
  // Another shared orifice and discharge time (and outputs) are what a pile is for.
  EXPECT_NO_THROW((void)run_silo(other_orifice(), {dir_ / "accepted", false, pile}));
}

TEST_F(PileTest, APileForAnOrificeOfItsOwnServesOnlyThatOrifice) {
  const fs::path pile = dir_ / "d6.pile";
  SiloConfig c = small_silo(6.0);
  c.protocol.max_preparation_time = 1.0;
  c.protocol.discharge_time = 0.1;
  (void)prepare_pile(c, pile);
  EXPECT_NO_THROW((void)run_silo(c, {dir_ / "same", false, pile}));
  SiloConfig other = c;
  other.silo.orifice = 3.8;
  try {
    (void)run_silo(other, {dir_ / "other", false, pile});
    ADD_FAILURE() << "a pile for D = 6 must be refused for D = 3.8";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("silo.closed_floor (pile: \"orifice 6\", run: \"shared\")"),
        std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "other"));
}

TEST_F(PileTest, AMissingOrForeignPileIsRefused) {
  const fs::path junk = dir_ / "junk.pile";
  std::ofstream(junk) << "not a pile";
  EXPECT_THROW((void)run_silo(small_silo(3.0), {dir_ / "a", false, junk}), std::invalid_argument);
  EXPECT_THROW((void)run_silo(small_silo(3.0), {dir_ / "b", false, dir_ / "none"}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "a"));
}

}  // namespace
}  // namespace anomdiff::dem
