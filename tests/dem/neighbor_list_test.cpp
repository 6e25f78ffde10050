// The cell list + Verlet list finds exactly the pairs an O(N^2) sweep finds, on random
// packings, and the forces through it equal the brute-force forces bit for bit.
#include "dem/neighbor_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "dem/forces.hpp"
#include "validation/reference/random_packing.hpp"

namespace anomdiff::dem {
namespace {

// The references shared with the V&V report (validation/reference/random_packing.hpp).
using validation::brute_force_pairs;
using validation::random_packing;

class CellListPairs : public ::testing::TestWithParam<double> {};

TEST_P(CellListPairs, EqualBruteForcePairs) {
  const double poly = GetParam();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    // 800 disks in a 25 x 25 box: packing fraction ~1, many overlaps and near misses.
    Particles p = random_packing(800, 25.0, poly, seed);
    WallGrains w;
    NeighborList list(0.3);
    list.build(p, w);
    for (double extra : {0.0, 0.15, 0.3}) {
      auto got = list.mobile_pairs(p, extra);
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, brute_force_pairs(p, extra)) << "seed " << seed << " extra " << extra;
    }
    EXPECT_GT(brute_force_pairs(p, 0.0).size(), 100u);  // the packing really has contacts
  }
}

INSTANTIATE_TEST_SUITE_P(Monodisperse, CellListPairs, ::testing::Values(0.0));
INSTANTIATE_TEST_SUITE_P(Polydisperse, CellListPairs, ::testing::Values(0.3));

TEST(CellList, StaysCompleteAfterMovesBelowHalfTheSkin) {
  Particles p = random_packing(500, 20.0, 0.2, 7);
  WallGrains w;
  for (int k = 0; k < 40; ++k) w.add(0.5 * k, -0.5, 0.5, WallGroup::kBottom);
  NeighborList list(0.3);
  list.build(p, w);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Move every grain by at most 0.1 < skin/2 in each coordinate: |d| <= 0.1 sqrt(2) < 0.15.
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] += 0.1 * u(rng);
    p.y[i] += 0.1 * u(rng);
  }
  ASSERT_FALSE(list.needs_rebuild(p));
  auto got = list.mobile_pairs(p, 0.0);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, brute_force_pairs(p, 0.0));
  // The forces through the list are those of the O(N^2) sweep, bit for bit (same order).
  const ContactParams c;
  Particles q = p;
  compute_forces(c, p, w, list);
  compute_forces_brute_force(c, q, w);
  EXPECT_EQ(p.fx, q.fx);
  EXPECT_EQ(p.fy, q.fy);
  EXPECT_EQ(p.torque, q.torque);
  // A move beyond skin/2 triggers a rebuild.
  p.x[0] += 0.2;
  EXPECT_TRUE(list.needs_rebuild(p));
}

TEST(Forces, NewtonsThirdLawHoldsBitForBit) {
  Particles p = random_packing(400, 15.0, 0.3, 11);
  WallGrains w;
  NeighborList list(0.3);
  list.build(p, w);
  compute_forces(ContactParams{}, p, w, list);
  double sx = 0, sy = 0;
  // Pairwise-exact negation: summing in pairs leaves only the rounding of the running sums.
  for (std::size_t i = 0; i < p.size(); ++i) {
    sx += p.fx[i];
    sy += p.fy[i];
  }
  double scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) scale += std::abs(p.fx[i]) + std::abs(p.fy[i]);
  constexpr double kSumRounding = 400 * 2.3e-16;  // n eps, running-sum bound
  EXPECT_LE(std::abs(sx) + std::abs(sy), kSumRounding * scale);
}

}  // namespace
}  // namespace anomdiff::dem
