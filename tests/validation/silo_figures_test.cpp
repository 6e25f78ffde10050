// The figures' gnuplot scripts: decade tick labels on log axes, fig. 1's colours centred on
// v_y = 0 for each of the three orifices, enhanced text for sub- and superscripts. The scripts
// are checked rather than the PNGs (gnuplot may be missing; the .gp is written regardless).
#include "validation/figures/silo_figures.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace anomdiff::validation {
namespace {

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

// An orifice whose stationary field runs from -speed (the outlet's jet) to +0.1 d/tau.
OrificeEvidence evidence(double orifice, double speed) {
  OrificeEvidence e;
  e.orifice = orifice;
  e.stationary_field = {{0.0, 1.0, -speed, 0.01, 4}, {2.0, 41.0, 0.1, 0.01, 4}};
  e.field_windows.push_back({0.0, 2.0, e.stationary_field});
  e.velocity.t_start = {0.0, 1.0};
  e.velocity.t_end = {1.0, 2.0};
  e.velocity.vy = {-0.5, -1.0};
  e.t_stat.value = 1.0;
  e.stationary.ok = true;
  e.early.ok = true;
  for (int a = 0; a < 2; ++a) {
    e.stationary.curve[a] = {{0.01, 0.1, 1.0}, {1e-3, 1e-2, 1e-1}, {1e-5, 1e-3, 1e-2}};
    e.early.curve[a] = {{0.01, 0.1, 1.0}, {1e-3, 1e-2, 1e-1}, {1e-5, 1e-4, 1e-3}};
  }
  return e;
}

TEST(SiloFigures, DecadeTicksAndAPaletteCentredOnRest) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "anomdiff_silo_figures_test";
  std::filesystem::remove_all(dir);
  const std::vector<OrificeEvidence> ev = {evidence(3.8, 1.5), evidence(11.0, 4.25),
                                           evidence(16.0, 6.0)};
  static_cast<void>(write_silo_figures(ev, dir));

  const std::string fig1 = slurp(dir / "fig1_velocity_field.gp");
  EXPECT_NE(fig1.find("pngcairo enhanced"), std::string::npos);
  // +-max|v_y| per orifice (the jet, not the slow upward cell), white at 0.
  EXPECT_NE(fig1.find("set cbrange [-1.5:1.5]"), std::string::npos) << fig1;
  EXPECT_NE(fig1.find("set cbrange [-4.25:4.25]"), std::string::npos) << fig1;
  EXPECT_NE(fig1.find("set cbrange [-6:6]"), std::string::npos) << fig1;
  EXPECT_NE(fig1.find("(-1 'blue', 0 'white', 1 'red')"), std::string::npos) << fig1;
  // All three orifices, one panel each (one window).
  EXPECT_EQ(count(fig1, "plot 'fig1_velocity_field.dat'"), 3u);
  for (const char* d : {"'3.8 d,", "'11 d,", "'16 d,"}) {
    EXPECT_NE(fig1.find(d), std::string::npos) << d;
  }

  for (const char* log_figure : {"fig4_msd_vs_displacement.gp", "fig6_early_msd.gp"}) {
    const std::string gp = slurp(dir / log_figure);
    EXPECT_NE(gp.find("set format x \"10^{%L}\""), std::string::npos) << log_figure;
    EXPECT_NE(gp.find("set format y \"10^{%L}\""), std::string::npos) << log_figure;
  }
  EXPECT_NE(slurp(dir / "fig_velocity_series.gp").find("t_{stat}"), std::string::npos);

  // Deterministic: the same evidence writes the same scripts.
  static_cast<void>(write_silo_figures(ev, dir));
  EXPECT_EQ(slurp(dir / "fig1_velocity_field.gp"), fig1);
  std::filesystem::remove_all(dir);
}

TEST(SiloFigures, WithoutGnuplotEachFigureSaysWhyAndKeepsItsDataAndScript) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "anomdiff_silo_figures_no_gnuplot";
  std::filesystem::remove_all(dir);
  const char* old = std::getenv("ANOMDIFF_GNUPLOT");
  const std::string saved = old ? old : "";
  ::setenv("ANOMDIFF_GNUPLOT", "/nonexistent/gnuplot", 1);
  const std::vector<OrificeEvidence> one = {evidence(11.0, 4.25)};
  const SiloFigures figures = write_silo_figures(one, dir);
  if (old) {
    ::setenv("ANOMDIFF_GNUPLOT", saved.c_str(), 1);
  } else {
    ::unsetenv("ANOMDIFF_GNUPLOT");
  }
  EXPECT_TRUE(figures.written.empty());
  ASSERT_FALSE(figures.not_drawn.empty());
  for (const std::string& why : figures.not_drawn) {
    EXPECT_NE(why.find(": gnuplot not found (looked for ANOMDIFF_GNUPLOT=/nonexistent/gnuplot)"),
              std::string::npos)
        << why;
  }
  EXPECT_EQ(figures.not_drawn.front().rfind("fig1_velocity_field.png: ", 0), 0u);
  EXPECT_TRUE(std::filesystem::exists(dir / "fig1_velocity_field.gp"));
  EXPECT_TRUE(std::filesystem::exists(dir / "fig1_velocity_field.dat"));
  EXPECT_FALSE(std::filesystem::exists(dir / "fig1_velocity_field.png"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anomdiff::validation
