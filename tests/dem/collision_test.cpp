// Two-disk head-on collision: the simulator (dem::System: cell list, kernel, velocity Verlet)
// must reproduce the contact time and the restitution coefficient of an independent GSL
// integration of the same contact ODE (validation/reference/two_disk_collision.hpp) to within
// its time-discretisation error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "validation/reference/two_disk_collision.hpp"

namespace anomdiff::dem {
namespace {

using validation::CollisionOutcome;
using validation::contact_ode_collision;
using validation::simulated_collision;

constexpr double kPaperDt = 1.25e-4;

// With damping, the damping force is evaluated at the half-step velocity (dem/integrator.hpp),
// a first-order error. The test measures the order from dt and dt/2 (expected 1), bounds the
// relative error at the paper's dt by one step's relative damping increment
// h = gamma_n dt / m* = 0.025, and checks that the Richardson extrapolation 2 X(dt/2) - X(dt)
// leaves only the second-order residual, relative size h^2.
//
// The clamped law (F_n >= 0) is used here because its collisions end at every speed; the
// printed law's sticking is checked below.
TEST(TwoDiskCollision, MatchesTheContactOdeWithDamping) {
  ContactParams c;  // paper values
  c.clamp_normal_force = true;
  const double h = c.gamma_n * kPaperDt / 0.5;
  const double kFirstOrderBound = h;       // relative error at the paper's dt
  const double kSecondOrderBound = h * h;  // relative residual after Richardson extrapolation
  constexpr double kOrderTolerance = 0.1;  // the O(h^2) correction shifts the order by ~h
  for (double v0 : {0.5, 2.0, 8.0}) {
    const CollisionOutcome ref = contact_ode_collision(c, v0);
    const CollisionOutcome a = simulated_collision(c, v0, kPaperDt);
    const CollisionOutcome b = simulated_collision(c, v0, kPaperDt / 2);
    const double ea = std::fabs(a.restitution - ref.restitution);
    const double eb = std::fabs(b.restitution - ref.restitution);
    const double ta = std::fabs(a.contact_time - ref.contact_time);
    const double tb = std::fabs(b.contact_time - ref.contact_time);
    const double e_rich = 2 * b.restitution - a.restitution;
    const double t_rich = 2 * b.contact_time - a.contact_time;
    std::printf(
        "v0 %.1f: ref e = %.8f t_c = %.8f | dt: e = %.8f t_c = %.8f | dt/2: e = %.8f "
        "t_c = %.8f | order e %.3f t %.3f | Richardson rel. err e %.1e t %.1e\n",
        v0, ref.restitution, ref.contact_time, a.restitution, a.contact_time, b.restitution,
        b.contact_time, std::log2(ea / eb), std::log2(ta / tb),
        std::fabs(e_rich / ref.restitution - 1), std::fabs(t_rich / ref.contact_time - 1));
    EXPECT_LE(ea, kFirstOrderBound * ref.restitution);
    EXPECT_LE(ta, kFirstOrderBound * ref.contact_time);
    EXPECT_NEAR(std::log2(ea / eb), 1.0, kOrderTolerance);
    EXPECT_NEAR(std::log2(ta / tb), 1.0, kOrderTolerance);
    EXPECT_LE(std::fabs(e_rich - ref.restitution), kSecondOrderBound * ref.restitution);
    EXPECT_LE(std::fabs(t_rich - ref.contact_time), kSecondOrderBound * ref.contact_time);
  }
}

// Eq. (1) as printed (the default): the attractive tail holds slow disks together (both codes
// find no separation within kMaxContactTime below ~5 d/tau); faster collisions end, and agree
// to first order: the half-step damping error is O(h) relative to the velocity scale v0, so
// the restitution e = v_out / v0 differs by O(h) in absolute terms (e itself is small here).
TEST(TwoDiskCollision, ThePrintedLawSticksSlowContactsAndMatchesTheOdeAboveThat) {
  const ContactParams c;
  const double h = c.gamma_n * kPaperDt / 0.5;
  for (double v0 : {0.5, 2.0, 4.0}) {
    const CollisionOutcome ref = contact_ode_collision(c, v0);
    const CollisionOutcome a = simulated_collision(c, v0, kPaperDt);
    EXPECT_FALSE(ref.separated) << "v0 = " << v0;
    EXPECT_FALSE(a.separated) << "v0 = " << v0;
  }
  for (double v0 : {8.0, 12.0, 16.0}) {
    const CollisionOutcome ref = contact_ode_collision(c, v0);
    const CollisionOutcome a = simulated_collision(c, v0, kPaperDt);
    std::printf("printed law v0 %.0f: ref e = %.6f t_c = %.6f | dt: e = %.6f t_c = %.6f\n", v0,
                ref.restitution, ref.contact_time, a.restitution, a.contact_time);
    ASSERT_TRUE(ref.separated && a.separated) << "v0 = " << v0;
    EXPECT_LE(std::fabs(a.restitution - ref.restitution), h) << "v0 = " << v0;
    EXPECT_LE(std::fabs(a.contact_time - ref.contact_time), h * ref.contact_time) << "v0 = " << v0;
  }
}

// With damping off the contact is elastic: e = 1, and velocity Verlet's energy error during
// the contact shrinks as dt^2 (measured order, expected 2).
TEST(TwoDiskCollision, ConservesEnergyToSecondOrderWithoutDamping) {
  ContactParams c;
  c.gamma_n = 0.0;
  c.gamma_s = 0.0;
  const double v0 = 2.0;
  const CollisionOutcome ref = contact_ode_collision(c, v0);
  double prev = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double dt = kPaperDt / (1 << k);
    const CollisionOutcome o = simulated_collision(c, v0, dt);
    std::printf("dt %.4e: max energy error %.3e  e = %.12f  t_c = %.10f (ref %.10f)\n", dt,
                o.max_energy_error, o.restitution, o.contact_time, ref.contact_time);
    if (k > 0) {
      const double order = std::log2(prev / o.max_energy_error);
      std::printf("  measured order %.3f\n", order);
      constexpr double kOrderTolerance = 0.1;  // asymptotic regime: (omega dt)^2 < 1e-3
      EXPECT_NEAR(order, 2.0, kOrderTolerance);
    }
    prev = o.max_energy_error;
  }
}

}  // namespace
}  // namespace anomdiff::dem
