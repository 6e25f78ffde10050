// The silo's velocity heat map (dem/velocity_field_plot.hpp): the colour scale is diverging and
// symmetric about rest. gnuplot is replaced by a missing program, so that the script is kept
// and read on any machine.
#include "dem/velocity_field_plot.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/testing/scoped_env.hpp"
#include "tests/testing/temp_dir_test.hpp"

namespace anomdiff::dem {
namespace {

namespace fs = std::filesystem;
using testing::ScopedEnv;

class VelocityFieldHeatMap : public testing::TempDirTest {};

TEST_F(VelocityFieldHeatMap, VelocityMapsUseADivergingPaletteSymmetricAboutRest) {
  // Without gnuplot the script is kept, so its colour settings can be read on any machine.
  const ScopedEnv env("ANOMDIFF_GNUPLOT", (dir_ / "no-such-gnuplot").string());
  // Most samples move down at up to 3 d/tau, a few up at 0.5: the range is [-3, 3], not
  // [-3, 0.5], so that white is rest and equal speeds have equal colours up and down.
  std::vector<VelocityFieldRow> rows;
  for (int k = 0; k < 10; ++k) rows.push_back({0, 0.0, 1.0, 0.5 + k, 0.5, -3.0 * k / 9.0, 100});
  rows.push_back({0, 0.0, 1.0, 0.5, 1.5, 0.5, 100});
  const core::GnuplotResult r = plot_velocity_field(dir_, "field", rows, VelocityFieldPlot{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("gnuplot not found"), std::string::npos) << r.error;
  const std::string gp = read(dir_ / "field.gp");
  EXPECT_NE(gp.find("set palette defined (-1 'blue', 0 'white', 1 'red')"), std::string::npos)
      << gp;
  EXPECT_NE(gp.find("set cbrange [-3:3]"), std::string::npos) << gp;
  EXPECT_TRUE(fs::exists(dir_ / "field_plot.dat"));
  EXPECT_FALSE(fs::exists(dir_ / "field.png"));
}

}  // namespace
}  // namespace anomdiff::dem
