// The vector drift (dem/drift_pass.hpp) on every dispatch target this CPU runs, against the
// scalar HalfKick and drift of dem/integrator.hpp, bit for bit, on a range whose ends are not
// multiples of any lane count (the vector body and the scalar tail both run), leaving the
// grains outside it untouched; and the largest displacement it returns is the scalar loop's.
#include "dem/drift_pass.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "dem/integrator.hpp"
#include "dem/pair_pass.hpp"

namespace anomdiff::dem {
namespace {

struct Grains {
  std::vector<double> x, y, vx, vy, omega, fx, fy, torque, inv_mass, inv_inertia, x0, y0;

  explicit Grains(std::size_t n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-3.0, 3.0), positive(0.5, 4.0);
    for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &x0, &y0}) {
      for (std::size_t i = 0; i < n; ++i) v->push_back(u(rng));
    }
    for (auto* v : {&inv_mass, &inv_inertia}) {
      for (std::size_t i = 0; i < n; ++i) v->push_back(positive(rng));
    }
  }
  DriftArrays arrays(bool measure) {
    return {x.data(),
            y.data(),
            vx.data(),
            vy.data(),
            omega.data(),
            fx.data(),
            fy.data(),
            torque.data(),
            inv_mass.data(),
            inv_inertia.data(),
            measure ? x0.data() : nullptr,
            measure ? y0.data() : nullptr};
  }
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(DriftPass, EveryDispatchTargetEqualsTheScalarHalfKickAndDriftBitForBit) {
  constexpr std::size_t n = 203, begin = 3, end = 198;
  constexpr double dt = 1.25e-4, gravity = 1.0;
  // The reference: HalfKick and the drift, grain by grain, on grains [begin, end).
  Grains want(n, 5);
  double want_max2 = 0.0, want_lowest = std::numeric_limits<double>::infinity();
  {
    Particles p;
    for (std::size_t i = 0; i < n; ++i) p.add(0.0, 0.0, 0.5, 1.0, static_cast<long>(i));
    p.x = want.x, p.y = want.y, p.vx = want.vx, p.vy = want.vy, p.omega = want.omega;
    p.fx = want.fx, p.fy = want.fy, p.torque = want.torque;
    p.inv_mass = want.inv_mass, p.inv_inertia = want.inv_inertia;
    const HalfKick kick(p, dt, gravity);
    for (std::size_t i = begin; i < end; ++i) {
      kick(i);
      p.x[i] += dt * p.vx[i];
      p.y[i] += dt * p.vy[i];
      const double dx = p.x[i] - want.x0[i], dy = p.y[i] - want.y0[i];
      want_max2 = std::max(want_max2, dx * dx + dy * dy);
      want_lowest = std::min(want_lowest, p.y[i]);
    }
    want.x = p.x, want.y = p.y, want.vx = p.vx, want.vy = p.vy, want.omega = p.omega;
  }
  const std::vector<std::int64_t> targets = pair_pass_targets();
  ASSERT_FALSE(targets.empty());
  for (const std::int64_t target : targets) {
    force_pair_pass_target(target);
    const std::string name = pair_pass_target();
    for (bool measure : {true, false}) {
      Grains got(n, 5);
      const DriftExtent e = drift_grains(got.arrays(measure), begin, end, dt, 0.5 * dt, gravity);
      EXPECT_TRUE(same_bits(got.x, want.x)) << name;
      EXPECT_TRUE(same_bits(got.y, want.y)) << name;
      EXPECT_TRUE(same_bits(got.vx, want.vx)) << name;
      EXPECT_TRUE(same_bits(got.vy, want.vy)) << name;
      EXPECT_TRUE(same_bits(got.omega, want.omega)) << name;
      EXPECT_EQ(e.max_displacement2, measure ? want_max2 : 0.0) << name;
      EXPECT_EQ(e.lowest_y, want_lowest) << name;
    }
  }
  force_pair_pass_target(0);
  EXPECT_GT(want_max2, 0.0);  // the displacements were measured at all
}

// The lowest height a drift reports keeps a NaN height (a caller that skips its exit scan when
// nobody is below the exit must not skip a NaN), wherever the NaN falls: in a vector's lanes or
// in the scalar tail, on every target.
TEST(DriftPass, TheLowestHeightKeepsANaNOnEveryTarget) {
  constexpr std::size_t n = 203;
  constexpr double dt = 1.25e-4, gravity = 1.0;
  for (const std::int64_t target : pair_pass_targets()) {
    force_pair_pass_target(target);
    const std::string name = pair_pass_target();
    for (const std::size_t at : {std::size_t{0}, std::size_t{77}, n - 1}) {
      Grains g(n, 6);
      g.y[at] = std::numeric_limits<double>::quiet_NaN();
      const DriftExtent e = drift_grains(g.arrays(true), 0, n, dt, 0.5 * dt, gravity);
      EXPECT_TRUE(std::isnan(e.lowest_y)) << name << " NaN at " << at;
    }
    Grains none(n, 6);
    EXPECT_EQ(drift_grains(none.arrays(true), 5, 5, dt, 0.5 * dt, gravity).lowest_y,
              std::numeric_limits<double>::infinity())
        << name;
  }
  force_pair_pass_target(0);
  const DriftExtent nan{0.0, std::numeric_limits<double>::quiet_NaN()}, one{1.0, 2.0};
  EXPECT_TRUE(std::isnan(both(nan, one).lowest_y));
  EXPECT_TRUE(std::isnan(both(one, nan).lowest_y));
  EXPECT_EQ(both(one, DriftExtent{0.5, -3.0}).lowest_y, -3.0);
  EXPECT_EQ(both(one, DriftExtent{0.5, -3.0}).max_displacement2, 1.0);
}

// The second half kick of the force loop (HalfKick's block form, dem/pair_loop.hpp) on every
// target, against HalfKick grain by grain: the same velocities bit for bit, positions untouched.
TEST(DriftPass, EveryDispatchTargetEqualsTheScalarHalfKickBitForBit) {
  constexpr std::size_t n = 203, begin = 3, end = 198;
  constexpr double dt = 1.25e-4, gravity = 1.0;
  auto particles_of = [](const Grains& g) {
    Particles p;
    for (std::size_t i = 0; i < n; ++i) p.add(0.0, 0.0, 0.5, 1.0, static_cast<long>(i));
    p.x = g.x, p.y = g.y, p.vx = g.vx, p.vy = g.vy, p.omega = g.omega;
    p.fx = g.fx, p.fy = g.fy, p.torque = g.torque;
    p.inv_mass = g.inv_mass, p.inv_inertia = g.inv_inertia;
    return p;
  };
  Particles want = particles_of(Grains(n, 8));
  const HalfKick one_by_one(want, dt, gravity);
  for (std::size_t i = begin; i < end; ++i) one_by_one(i);
  const std::vector<std::int64_t> targets = pair_pass_targets();
  ASSERT_FALSE(targets.empty());
  for (const std::int64_t target : targets) {
    force_pair_pass_target(target);
    const std::string name = pair_pass_target();
    Particles got = particles_of(Grains(n, 8));
    const HalfKick block(got, dt, gravity);
    block(begin, end);
    EXPECT_TRUE(same_bits(got.vx, want.vx)) << name;
    EXPECT_TRUE(same_bits(got.vy, want.vy)) << name;
    EXPECT_TRUE(same_bits(got.omega, want.omega)) << name;
    EXPECT_TRUE(same_bits(got.x, want.x)) << name;
    EXPECT_FALSE(same_bits(got.vx, Grains(n, 8).vx)) << name;  // it kicked at all
  }
  force_pair_pass_target(0);
}

}  // namespace
}  // namespace anomdiff::dem
