// Whole-run checks of a silo discharge with reinsertion (issue "dem: the paper's silo as the
// paper ran it", section 1), at a size that runs in seconds: the pile keeps its grains and its
// height, reinserted grains land soon and slowly, and nothing rains onto the pile. The
// reinsertion rule that stacked every grain above the previous one (a column climbing at
// W d/tau, no grain ever landing) fails every one of these. The same checks at the paper's
// scale (5000 grains, 16 d, >= 40 tau) run under the `long` label and in bench/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "dem/detail/json_forms.hpp"  // the summary as a JSON object
#include "dem/run_silo.hpp"

namespace anomdiff::dem {
namespace {

namespace fs = std::filesystem;

TEST(WholeRun, ThePileKeepsItsGrainsAndHeightAndReinsertedGrainsLandGently) {
  SiloConfig c;
  c.silo.grains = 1000;
  c.silo.width = 30.0;
  c.silo.orifice = 4.0;
  c.protocol.seed = 11;
  c.protocol.settle_ke_per_grain = 1e-3;  // a quick, loose settling: the discharge is tested
  c.protocol.max_preparation_time = 40.0;
  c.protocol.discharge_time = 20.0;  // the minimum discharge
  c.output.png = false;
  c.output.lammps_dump = false;
  c.output.quiet = true;
  const fs::path dir =
      fs::temp_directory_path() /
      ("anomdiff_whole_run_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  const RunSiloResult r = run_silo(c, {dir, false, {}});
  ASSERT_TRUE(r.completed);
  const nlohmann::json s = to_json(r.summary);
  const nlohmann::json& pile = s.at("pile");
  std::printf("%s\n", pile.dump(1).c_str());
  std::printf("discharged %ld, flow rate %s\n", s.at("discharged").get<long>(),
              s.at("flow_rate").dump().c_str());

  // Grains recirculate: several hundred exits, each one put back.
  const long exits = s.at("discharged").get<long>();
  ASSERT_GT(exits, 50) << "too few exits to test the reinsertion";

  // (b) the figure: the fill height stays within +-5 % of its value at opening.
  EXPECT_LT(pile.at("fill_height_max_relative_change").get<double>(), 0.05);

  // (a) airborne grains <= 1 % of the grains at every sample. At this flow (W ~ 5 grains/tau)
  // the number of reinserted grains in flight is about Poisson with mean W * 0.32 tau ~ 1.6
  // (dem/reinsertion.hpp): P(> 10 at one of ~60 independent flight times) ~ 1e-4; the old
  // rule had 1 % of the grains in the air within 2 tau, all of them for good.
  EXPECT_LE(pile.at("in_flight_max").get<double>(), 0.01 * c.silo.grains);
  EXPECT_LE(pile.at("airborne_max_fraction").get<double>(), 0.01);

  // (c) the largest impact speed stays below the time-step check's reference speed: the
  // landing speed exactly, and any collision inside the silo through the sampled grain speed
  // (an approach speed is at most the sum of two grains' speeds).
  const double reference = pile.at("reference_impact_speed").get<double>();
  EXPECT_LT(pile.at("largest_landing_speed").get<double>(), reference);
  EXPECT_LT(2.0 * pile.at("largest_grain_speed_sampled").get<double>(), reference);

  // surface.csv, which these figures come from, has one row per energy_dt from the opening.
  std::ifstream in(dir / "surface.csv");
  std::string line;
  long rows = 0;
  std::getline(in, line);
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, pile.at("samples").get<long>());
  const double expected_rows = c.protocol.discharge_time / c.output.energy_dt + 1;
  EXPECT_NEAR(static_cast<double>(rows), expected_rows, 1.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::dem
