// A small closed silo, prepared by the paper's protocol (lattice, Gaussian velocities, hopper,
// settling): the settled pile is static and the walls carry its weight. And the same seed
// gives bit-identical states with 1 and 2 OpenMP threads, through filling and discharge.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "dem/forces.hpp"
#include "dem/run_silo.hpp"
#include "dem/simulation.hpp"

namespace anomdiff::dem {
namespace {

SiloConfig small_silo() {
  SiloConfig c;
  c.silo.grains = 120;
  c.silo.width = 10.0;
  c.silo.orifice = 3.0;
  c.protocol.seed = 5;
  return c;
}

TEST(SettledPile, IsStaticAndTheWallsCarryItsWeight) {
  SiloConfig c = small_silo();
  c.protocol.open_outlet = false;
  c.protocol.settle_ke_per_grain = 1e-6;  // stricter than the default: a pile at rest
  omp_set_num_threads(1);
  SiloSimulation sim(c);
  const long cap = std::lround(c.protocol.max_preparation_time / c.integrator.dt);
  while (!sim.settled() && sim.steps() < cap) sim.step();
  ASSERT_TRUE(sim.settled()) << "not settled within the cap of " << c.protocol.max_preparation_time;
  std::printf("settled at t = %.2f tau\n", sim.time());
  const double n = c.silo.grains;
  const double ke_max = c.protocol.settle_ke_per_grain * n;  // the settling criterion
  ASSERT_LT(sim.system().kinetic_energy(), ke_max);

  // Watch the pile for T = 2 tau.
  const double T = 2.0;
  const long steps = std::lround(T / c.integrator.dt);
  const Particles start = sim.system().particles;
  double mass = 0.0;
  for (double im : start.inv_mass) mass += 1.0 / im;
  double fy_sum = 0.0, fy_bottom = 0.0, ke_peak = 0.0, ke_sum = 0.0;
  for (long k = 0; k < steps; ++k) {
    sim.step();
    const WallLoad load =
        wall_load(c.contact, sim.system().particles, sim.system().walls, sim.system().list);
    for (int g = 0; g < 4; ++g) fy_sum += load.fy[g];
    fy_bottom += load.fy[0] + load.fy[2];  // bottom row and plug
    const double ke = sim.system().kinetic_energy();
    ke_peak = std::max(ke_peak, ke);
    ke_sum += ke;
  }
  const double fy_mean = -fy_sum / steps;  // the walls are pushed down
  const double bottom_share = -fy_bottom / steps / mass;
  double drift = 0.0;
  const Particles& end = sim.system().particles;
  for (std::size_t i = 0; i < end.size(); ++i) {
    drift = std::max(drift, std::hypot(end.x[i] - start.x[i], end.y[i] - start.y[i]));
  }
  // Momentum balance: mean wall force - weight = Delta P / T, |Delta P| <= 2 sqrt(2 M KE_peak).
  const double kMomentumBound = 2.0 * std::sqrt(2.0 * mass * ke_peak) / T;
  // Static: no grain moves further than if all of KE_peak sat in one unit-mass grain for the
  // whole time (the kinetic energy itself may flicker above the threshold: the law has no
  // static friction, so small rearrangements never stop entirely).
  const double kDriftBound = std::sqrt(2.0 * ke_peak) * T;
  std::printf(
      "wall load %.6f (weight %.1f, bound %.2e), bottom share %.4f, max drift %.2e d "
      "(bound %.2e), KE/N mean %.2e peak %.2e\n",
      fy_mean, mass, kMomentumBound, bottom_share, drift, kDriftBound, ke_sum / steps / n,
      ke_peak / n);
  EXPECT_NEAR(fy_mean, mass, kMomentumBound);
  EXPECT_LT(drift, kDriftBound);
}

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalStates) {
  SiloConfig c = small_silo();
  c.protocol.max_preparation_time = 2.0;  // open at the cap, mid-filling: both phases run
  c.protocol.discharge_time = 0.5;
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    SiloSimulation sim(c);
    while (!sim.finished()) sim.step();
    return sim.state();
  };
  const SiloSimulation::State a = run(1);
  const SiloSimulation::State b = run(2);
  omp_set_num_threads(1);
  ASSERT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.particles.x, b.particles.x);
  EXPECT_EQ(a.particles.y, b.particles.y);
  EXPECT_EQ(a.particles.vx, b.particles.vx);
  EXPECT_EQ(a.particles.vy, b.particles.vy);
  EXPECT_EQ(a.particles.omega, b.particles.omega);
  EXPECT_EQ(a.particles.fx, b.particles.fx);
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(a.exit_times, b.exit_times);
  EXPECT_GT(a.steps, 0);
}

// step(false) runs the next step's drift in the force pass where nobody looks (System::kick
// with then_drift): through filling, settling checks, the opening, exits, reinsertions and
// landings (followed from what the fused kick recorded) the states it passes through are
// those of step(), bit for bit, wherever a caller may look; mid-step it refuses to be saved.
TEST(Determinism, UnobservedStepsGiveTheStatesOfObservedOnes) {
  SiloConfig c = small_silo();
  c.protocol.max_preparation_time = 6.0;  // settling checks, then the opening at the cap
  c.protocol.discharge_time = 3.0;
  omp_set_num_threads(1);
  SiloSimulation every(c), fused(c);
  long looked = 0, mid_steps = 0, mid_steps_in_flight = 0;
  while (!every.finished()) {
    const bool look = every.steps() % 97 == 0;  // a caller looking now and then
    every.step();
    fused.step(look);
    if (fused.mid_step()) {
      ++mid_steps;
      if (fused.grains_in_flight() > 0) ++mid_steps_in_flight;
      EXPECT_THROW((void)fused.state(), std::logic_error);
      continue;
    }
    ++looked;
    const SiloSimulation::State a = every.state(), b = fused.state();
    ASSERT_EQ(a.steps, b.steps);
    ASSERT_EQ(a.particles.x, b.particles.x) << "step " << a.steps;
    ASSERT_EQ(a.particles.vx, b.particles.vx) << "step " << a.steps;
    ASSERT_EQ(a.particles.omega, b.particles.omega) << "step " << a.steps;
    ASSERT_EQ(a.particles.fy, b.particles.fy) << "step " << a.steps;
    ASSERT_EQ(a.particles.id, b.particles.id) << "step " << a.steps;
    ASSERT_EQ(a.in_flight, b.in_flight) << "step " << a.steps;
    ASSERT_EQ(a.exit_times, b.exit_times) << "step " << a.steps;
    ASSERT_EQ(a.max_landing_speed, b.max_landing_speed) << "step " << a.steps;
  }
  EXPECT_TRUE(fused.finished());
  EXPECT_FALSE(fused.mid_step());            // the last step is whole
  EXPECT_GT(every.exit_times().size(), 5U);  // exits, reinsertions and landings happened
  EXPECT_GT(mid_steps, 10 * looked / 2);     // most steps were fused, many were compared
  EXPECT_GT(looked, 100);
  EXPECT_GT(mid_steps_in_flight, 1000);  // landings were followed from fused kicks
  EXPECT_GT(every.max_landing_speed(), 0.0);
}

TEST(RunSiloOptions, AnEmptyOutDirIsRefusedBeforeAnythingRuns) {
  RunSiloOptions o;
  EXPECT_THROW(validate(o), std::invalid_argument);
  EXPECT_THROW((void)run_silo(SiloConfig{}, o), std::invalid_argument);
  o.out_dir = "somewhere";
  EXPECT_NO_THROW(validate(o));
}

}  // namespace
}  // namespace anomdiff::dem
