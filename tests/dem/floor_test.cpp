// The floor (dem/floor.hpp): rough by default (spacings 0.8-1 d, pockets >= 0.08 d deep), the
// same closed floor for the shared orifices 3.8, 11 and 16 d, and opening cuts a gap of
// exactly D for every orifice that fits, shared or not; the uniform floor stays available.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/floor.hpp"
#include "dem/simulation.hpp"

namespace anomdiff::dem {
namespace {

SiloConfig silo(double orifice, double width = 50.0) {
  SiloConfig c;
  c.silo.grains = 60;
  c.silo.width = width;
  c.silo.orifice = orifice;
  return c;
}

// Depth of the pocket between two touching-or-overlapping floor grains (diameter 1) at
// spacing s for a grain of diameter 1: how much lower it sits than on top of one of them.
double pocket_depth(double s) { return 1.0 - std::sqrt(1.0 - 0.25 * s * s); }

// Gap between the innermost floor grains after opening, edge to edge.
double opened_gap(const SiloConfig& c) {
  SiloSimulation sim(c);
  sim.open_outlet();
  const WallGrains& w = sim.system().walls;
  double left = -1e9, right = 1e9;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (w.group[k] != WallGroup::kBottom) continue;
    EXPECT_GE(std::abs(w.x[k]) - w.radius[k], 0.5 * c.silo.orifice - 1e-9) << "grain in the gap";
    if (w.x[k] < 0) left = std::max(left, w.x[k] + w.radius[k]);
    if (w.x[k] > 0) right = std::min(right, w.x[k] - w.radius[k]);
  }
  return right - left;
}

TEST(RoughFloor, IsRoughEverywhere) {
  for (double d : {3.8, 11.0, 16.0, 5.0, 6.0, 20.0}) {
    const std::vector<double> x = floor_centres(silo(d).silo);
    ASSERT_GT(x.size(), 40u);
    double smallest = 1e9, largest = 0.0;
    for (std::size_t k = 1; k < x.size(); ++k) {
      smallest = std::min(smallest, x[k] - x[k - 1]);
      largest = std::max(largest, x[k] - x[k - 1]);
    }
    // The figures: spacings 0.8-1.0 d; 0.8 d gives pockets 0.0835 d deep.
    EXPECT_GE(smallest, 0.8 - 1e-12) << "D = " << d;
    EXPECT_LE(largest, 1.0 + 1e-12) << "D = " << d;
    EXPECT_GE(pocket_depth(smallest), 0.08) << "D = " << d;
    EXPECT_LT(25.5 - x.back(), 1.0 + 1e-12) << "no hole next to the side wall, D = " << d;
    EXPECT_DOUBLE_EQ(x.front(), -x.back());
  }
}

TEST(RoughFloor, IsTheSameForTheSharedOrificesAndOpeningCutsExactlyD) {
  std::vector<SiloSimulation::State> closed;
  for (double d : kSharedOrifices) {
    const SiloConfig c = silo(d);
    EXPECT_TRUE(floor_is_shared(c.silo));
    closed.push_back(SiloSimulation(c).state());
    constexpr double kPosition = 1e-12;  // D/2 + 1/2 and back in floating point
    EXPECT_NEAR(opened_gap(c), d, kPosition) << "D = " << d;
  }
  for (std::size_t k = 1; k < closed.size(); ++k) {
    EXPECT_EQ(closed[k].walls.x, closed[0].walls.x);
    EXPECT_EQ(closed[k].walls.y, closed[0].walls.y);
    EXPECT_EQ(closed[k].particles.x, closed[0].particles.x);
    EXPECT_EQ(closed[k].particles.vx, closed[0].particles.vx);
  }
}

TEST(RoughFloor, AnyOtherOrificeGetsAFloorOfItsOwnAndIsExact) {
  for (double d : {3.0, 5.0, 6.0, 7.3, 20.0}) {
    for (double width : {20.0 + d, 50.0}) {
      const SiloConfig c = silo(d, width);
      EXPECT_FALSE(floor_is_shared(c.silo));
      EXPECT_NEAR(opened_gap(c), d, 1e-12) << "D = " << d << ", W = " << width;
    }
  }
  EXPECT_EQ(floor_owner(silo(6.0).silo), "orifice 6");
  EXPECT_EQ(floor_owner(silo(11.0).silo), "shared");
}

TEST(UniformFloor, KeepsTheFlatFloorAsAnOption) {
  SiloConfig c = silo(3.8);
  c.silo.floor = FloorLayout::kUniform;
  const std::vector<double> x = floor_centres(c.silo);
  for (std::size_t k = 1; k < x.size(); ++k) EXPECT_NEAR(x[k] - x[k - 1], 0.1, 1e-12);
  EXPECT_NEAR(opened_gap(c), 3.8, 1e-12);
  EXPECT_TRUE(floor_is_shared(c.silo));
}

}  // namespace
}  // namespace anomdiff::dem
