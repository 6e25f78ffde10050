// LONG (label `long`, ~10 min): the whole-run checks of tests/dem/whole_run_test.cpp at the
// paper's scale: 5000 grains, a 50 d wide silo, the 16 d orifice, 20 tau of discharge (the
// issue's minimum). The pile keeps its grains (the grain area h(t) phi(t) is conserved),
// nothing rains onto it, and reinserted grains land far below the time step's reference
// impact speed. The fill height itself is printed and judged in docs/dem_lammps.md: it rises
// by the dilatancy of the flowing pile (measured 4.5 % at 16 d, 5.1 % at its peak).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "dem/detail/json_forms.hpp"  // the summary as a JSON object
#include "dem/run_silo.hpp"

namespace anomdiff::dem {
namespace {

namespace fs = std::filesystem;

TEST(WholeRunPaperScale, SixteenDiameterDischargeKeepsThePileAndHasNoRain) {
  SiloConfig c;  // the paper's defaults: 5000 grains, 50 d
  c.silo.orifice = 16.0;
  c.protocol.seed = 3;
  c.protocol.discharge_time = 20.0;
  c.output.png = false;
  c.output.lammps_dump = false;
  c.output.quiet = true;
  c.output.threads = 2;
  const fs::path dir = fs::temp_directory_path() /
                       ("anomdiff_whole_run_long_" +
                        std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  const RunSiloResult r = run_silo(c, {dir, false, {}});
  ASSERT_TRUE(r.completed);
  const nlohmann::json summary = to_json(r.summary);
  const nlohmann::json& pile = summary.at("pile");
  std::printf("%s\nflow rate %s\n", pile.dump(1).c_str(), summary.at("flow_rate").dump().c_str());
  // (a) the figure.
  EXPECT_LE(pile.at("airborne_max_fraction").get<double>(), 0.01);
  // (c) the figure: landings exactly, any other collision through the grain speeds.
  const double reference = pile.at("reference_impact_speed").get<double>();
  EXPECT_LT(pile.at("largest_landing_speed").get<double>(), reference);
  EXPECT_LT(2.0 * pile.at("largest_grain_speed_sampled").get<double>(), reference);
  // Grain area: the bulk packing phi excludes 5 d at the walls, the floor and the surface,
  // ~30 % of the pile's area, whose packing differs from the bulk's by a few per cent (wall
  // layering, loose surface): 2 % bounds the product's drift when no grain is lost.
  EXPECT_LT(pile.at("area_balance_max_deviation").get<double>(), 0.02);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::dem
