// The half-list force pass (dem/pair_kernel.hpp, dem/forces.cpp) against the reference: the
// half list indexes the full list consistently, the vector pair pass equals the scalar kernel
// bit for bit on every dispatch target, and the forces through the list equal the O(N^2) sweep bit
// for bit for every lever-arm choice, with and without attraction, and for any number of threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "dem/forces.hpp"
#include "dem/integrator.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/pair_pass.hpp"
#include "validation/reference/random_packing.hpp"

namespace anomdiff::dem {
namespace {

// Random packings (validation/reference/random_packing.hpp) with speeds and spins large
// enough for both tangential regimes.
Particles random_packing(int n, double box, double polydispersity, unsigned seed) {
  return validation::random_packing(n, box, polydispersity, seed, 4.0, 20.0);
}

WallGrains floor_of_grains(double box) {
  WallGrains w;
  for (int k = 0; 0.8 * k < box; ++k) w.add(0.8 * k, 0.3, 0.5, WallGroup::kBottom);
  return w;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<ContactParams> every_variant() {
  std::vector<ContactParams> out;
  for (LeverArm arm : {LeverArm::kRadius, LeverArm::kContactPoint, LeverArm::kLammps}) {
    for (bool clamp : {false, true}) {
      ContactParams c;
      c.lever_arm = arm;
      c.clamp_normal_force = clamp;
      out.push_back(c);
    }
  }
  return out;
}

TEST(HalfList, IndexesEveryFullListEntryOnce) {
  const Particles p = random_packing(600, 22.0, 0.3, 5);
  NeighborList list(0.3);
  list.build(p, WallGrains{});
  std::vector<int> uses(list.pair_count(), 0);
  std::size_t full_entries = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto nb = list.mobile_neighbors(i);
    const auto index = list.mobile_pair_index(i);
    ASSERT_EQ(nb.size(), index.size());
    full_entries += nb.size();
    for (std::size_t m = 0; m < nb.size(); ++m) {
      const int k = index[m];
      ASSERT_GE(k, 0);
      ASSERT_LT(static_cast<std::size_t>(k), list.pair_count());
      const int lo = std::min(static_cast<int>(i), nb[m]),
                hi = std::max(static_cast<int>(i), nb[m]);
      EXPECT_EQ(list.pair_first()[k], lo);
      EXPECT_EQ(list.pair_second()[k], hi);
      EXPECT_EQ(static_cast<int>(m) < list.lower_count(i), nb[m] < static_cast<int>(i));
      ++uses[k];
    }
  }
  EXPECT_EQ(full_entries, 2 * list.pair_count());  // each pair seen from both grains
  for (int u : uses) EXPECT_EQ(u, 2);
  EXPECT_GT(list.pair_count(), 500u);  // the packing is dense enough to matter
}

// Every dispatch target this CPU runs (dem/pair_pass.hpp) against the scalar kernel, bit for
// bit, on a chunk whose ends are not multiples of any lane count (the vector body and the
// scalar tail both run), leaving the entries outside the chunk untouched. Pairs at rest
// (v_s = +0: no tangential force) and pairs exactly at touching distance (out of contact) are
// in the list besides the random packing's.
void expect_every_target_equals_the_scalar_kernel(double polydispersity) {
  Particles p = random_packing(500, 18.0, polydispersity, 9);
  for (int k = 0; k < 16; ++k) {  // eight pairs, apart from the packing (y = 40 + ...)
    const double x = 3.0 * (k / 2), y = 40.0 + (k % 2) * (k < 8 ? 0.95 : 1.0);
    p.add(x, y, 0.5, 1.0, 1000 + k);  // k < 8: overlap 0.05 at rest; k >= 8: r = R_i + R_j
  }
  NeighborList list(0.3);
  list.build(p, WallGrains{});
  // Monodisperse: the pass broadcasts the common radius instead of gathering it. With the
  // arrays' length the pass loads a chunk's first grains by one contiguous load and a table
  // lookup where they lie within a vector's width (load_near in dem/pair_pass.cpp), without it
  // it gathers them: both are checked.
  const PairInputs gathered{p.x.data(),     p.y.data(),      p.vx.data(),         p.vy.data(),
                            p.omega.data(), p.radius.data(), list.common_radius()};
  PairInputs near = gathered;
  near.grains = p.size();
  if (polydispersity == 0.0) {
    ASSERT_EQ(list.common_radius(), 0.5);
  } else {
    ASSERT_TRUE(std::isnan(list.common_radius()));
  }
  const int* first = list.pair_first().data();
  const int* second = list.pair_second().data();
  const std::size_t pairs = list.pair_count(), begin = 3, end = pairs - 5;
  // For every lane count, some chunks of the vector body take the contiguous load and some the
  // gather (their first grains span a vector's width or more), so each target runs both.
  for (const std::size_t width : {2, 4, 8}) {
    int contiguous = 0, spread = 0;
    for (std::size_t k = begin; k + width <= end; k += width) {
      const bool close = first[k + width - 1] - first[k] < static_cast<int>(width);
      (close ? contiguous : spread) += 1;
    }
    EXPECT_GT(contiguous, 0) << width << " lanes";
    EXPECT_GT(spread, 0) << width << " lanes";
  }
  const PairForce untouched{-1.0, -2.0, -3.0, -4.0};
  const std::vector<std::int64_t> targets = pair_pass_targets();
  ASSERT_FALSE(targets.empty());
  const std::string best = pair_pass_target();
  for (const std::int64_t target : targets) {
    force_pair_pass_target(target);
    const std::string name = pair_pass_target();
    for (const auto& [in, how] : {std::pair{gathered, "gathered"}, std::pair{near, "near"}}) {
      for (const ContactParams& c : every_variant()) {
        std::vector<PairForce> out(pairs, untouched);
        evaluate_pairs(c, in, first, second, begin, end, out.data());
        int contacts = 0;
        for (std::size_t k = 0; k < pairs; ++k) {
          const PairForce one =
              (k >= begin && k < end) ? half_pair_force(c, in, first[k], second[k]) : untouched;
          EXPECT_TRUE(same_bits(one.fx, out[k].fx)) << name << " " << how << " pair " << k;
          EXPECT_TRUE(same_bits(one.fy, out[k].fy)) << name << " " << how << " pair " << k;
          EXPECT_TRUE(same_bits(one.torque_first, out[k].torque_first))
              << name << " " << how << " pair " << k;
          EXPECT_TRUE(same_bits(one.torque_second, out[k].torque_second))
              << name << " " << how << " pair " << k;
          contacts += one.fx != 0.0 || one.fy != 0.0;
        }
        EXPECT_GT(contacts, 100);  // both contacts and misses were exercised
        EXPECT_LT(contacts, static_cast<int>(pairs));
      }
    }
  }
  force_pair_pass_target(0);
  EXPECT_EQ(pair_pass_target(), best);  // the mock is undone
}

TEST(PairKernel, EveryDispatchTargetEqualsTheScalarKernelBitForBit) {
  expect_every_target_equals_the_scalar_kernel(0.3);
}

TEST(PairKernel, EveryDispatchTargetEqualsTheScalarKernelForOneRadiusBitForBit) {
  expect_every_target_equals_the_scalar_kernel(0.0);
}

// The wall pass (evaluate_wall_pairs) on every target against the scalar kernel with a grain
// at rest, bit for bit, over a chunk whose ends are not multiples of any lane count; the wall
// pairs are each grain's wall list, in its order.
TEST(PairKernel, EveryDispatchTargetEvaluatesTheWallPairsAsTheScalarKernelBitForBit) {
  for (const double polydispersity : {0.3, 0.0}) {
    const Particles p = random_packing(500, 18.0, polydispersity, 3);
    WallGrains w = floor_of_grains(18.0);
    for (int k = 0; 0.8 * k < 18.0; ++k) {  // and two side walls
      w.add(-0.3, 0.8 * k, 0.5, WallGroup::kSide);
      w.add(18.3, 0.8 * k, 0.5, WallGroup::kSide);
    }
    NeighborList list(0.3);
    list.build(p, w);
    const std::size_t pairs = list.wall_pair_count();
    ASSERT_GT(pairs, 100U);
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto [begin, end] = list.wall_pairs_of(i);
      ASSERT_EQ(begin, k);
      for (const int j : list.wall_neighbors(i)) {
        EXPECT_EQ(list.wall_pair_grain()[k], static_cast<int>(i));
        EXPECT_EQ(list.wall_pair_wall()[k], j);
        ++k;
      }
      ASSERT_EQ(end, k);
    }
    ASSERT_EQ(k, pairs);
    PairInputs in{p.x.data(),     p.y.data(),      p.vx.data(),          p.vy.data(),
                  p.omega.data(), p.radius.data(), list.common_radius(), p.size()};
    const WallInputs win{w.x.data(), w.y.data(), w.radius.data()};
    const int* grain = list.wall_pair_grain().data();
    const int* wall = list.wall_pair_wall().data();
    const std::size_t begin = 3, end = pairs - 5;
    const PairForce untouched{-1.0, -2.0, -3.0, -4.0};
    for (const std::int64_t target : pair_pass_targets()) {
      force_pair_pass_target(target);
      const std::string name = pair_pass_target();
      for (const ContactParams& c : every_variant()) {
        std::vector<PairForce> out(pairs, untouched);
        evaluate_wall_pairs(c, in, win, grain, wall, begin, end, out.data());
        int contacts = 0;
        for (std::size_t m = 0; m < pairs; ++m) {
          PairForce one = untouched;
          if (m >= begin && m < end) {
            const int j = wall[m];
            const BasicPairForce<double> f =
                pair_force(c, in.grain(grain[m]), grain_at_rest(w.x[j], w.y[j], w.radius[j]));
            one = {f.fx, f.fy, f.torque_first, f.torque_second};
            contacts += f.touching != 0.0;
          }
          EXPECT_TRUE(same_bits(one.fx, out[m].fx)) << name << " wall pair " << m;
          EXPECT_TRUE(same_bits(one.fy, out[m].fy)) << name << " wall pair " << m;
          EXPECT_TRUE(same_bits(one.torque_first, out[m].torque_first))
              << name << " wall pair " << m;
        }
        EXPECT_GT(contacts, 10);  // both contacts and misses were exercised
        EXPECT_LT(contacts, static_cast<int>(end - begin));
      }
    }
    force_pair_pass_target(0);
  }
}

TEST(PairKernel, ForcesEqualTheBruteForceSweepForEveryVariant) {
  for (const ContactParams& c : every_variant()) {
    for (unsigned seed : {1u, 2u}) {
      Particles p = random_packing(500, 18.0, 0.3, seed);
      const WallGrains w = floor_of_grains(18.0);
      NeighborList list(0.3);
      list.build(p, w);
      Particles q = p;
      compute_forces(c, p, w, list);
      compute_forces_brute_force(c, q, w);
      EXPECT_EQ(p.fx, q.fx) << "seed " << seed;
      EXPECT_EQ(p.fy, q.fy) << "seed " << seed;
      EXPECT_EQ(p.torque, q.torque) << "seed " << seed;
    }
  }
}

TEST(PairKernel, FusedKickEqualsForcesThenHalfKick) {
  const ContactParams c;
  Particles p = random_packing(400, 16.0, 0.2, 4);
  const WallGrains w = floor_of_grains(16.0);
  NeighborList list(0.3);
  list.build(p, w);
  Particles q = p;
  PairForces scratch;
  constexpr double kDt = 1.25e-4, kGravity = 1.0;
  for_each_contact_force(c, p, w, list, scratch, HalfKick(p, kDt, kGravity));
  compute_forces(c, q, w, list);
  half_kick(q, kDt, kGravity);
  EXPECT_EQ(p.fx, q.fx);
  EXPECT_EQ(p.vx, q.vx);
  EXPECT_EQ(p.vy, q.vy);
  EXPECT_EQ(p.omega, q.omega);
}

TEST(PairKernel, ForcesDoNotDependOnTheThreadCount) {
  const ContactParams c;
  Particles p = random_packing(700, 21.0, 0.3, 6);
  const WallGrains w = floor_of_grains(21.0);
  NeighborList list(0.3);
  list.build(p, w);
  Particles q = p;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  compute_forces(c, p, w, list);
  omp_set_num_threads(3);  // an odd count: uneven static chunks of pairs and of grains
  compute_forces(c, q, w, list);
  omp_set_num_threads(saved);
  EXPECT_EQ(p.fx, q.fx);
  EXPECT_EQ(p.fy, q.fy);
  EXPECT_EQ(p.torque, q.torque);
}

}  // namespace
}  // namespace anomdiff::dem
