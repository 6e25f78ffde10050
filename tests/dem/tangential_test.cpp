// The tangential law, Eq. (2), on a disk sliding on a wall of fixed grains. The wall is one
// fixed grain of radius R_w = 1e5 d, flat to 1e-5 over the path of the disk, so that the
// analytic results for a disk (I = m R^2 / 2) on a plane apply:
//   * Coulomb regime (|v_s| > mu F_n / gamma_s): F_t = mu m g, so v_x = v0 - mu g t and the
//     contact-point slip v_s = v0 - 3 mu g t; sliding ends at t* = v0 / (3 mu g).
//   * Damping regime (|v_s| below the cap): F_t = -gamma_s v_s, so v_s decays exponentially at
//     the rate gamma_s (1/m + R^2/I) = 3 gamma_s / m.
//   * Rolling: angular momentum about the contact point is conserved by every kick, so the
//     final speed is exactly 2 v0 / 3 whichever regime ended the sliding.
// Plus one-step checks of the geometry: the sign of v_s and the torque on a spinning disk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dem/system.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::dem {
namespace {

constexpr double kWallRadius = 1e5;

struct Sample {
  double t, vx, omega, vs;
};

std::vector<Sample> slide(double v0, double dt, double t_end, const ContactParams& c) {
  System s;
  s.contact = c;
  s.dt = dt;
  s.walls.add(0.0, -kWallRadius, kWallRadius, WallGroup::kBottom);
  const double xi_eq = std::pow(1.0 / c.kn, 2.0 / 3.0);  // k xi^{3/2} = m g: no bounce
  s.particles.add(0.0, 0.5 - xi_eq, 0.5, 1.0, 0);
  s.particles.vx[0] = v0;
  s.refresh_forces();
  std::vector<Sample> out;
  const long steps = std::lround(t_end / dt);
  for (long k = 0; k <= steps; ++k) {
    const Particles& p = s.particles;
    out.push_back({k * dt, p.vx[0], p.omega[0], p.vx[0] + 0.5 * p.omega[0]});
    s.step();
  }
  return out;
}

TEST(TangentialLaw, CoulombSlidingThenRolling) {
  const ContactParams c;
  const double v0 = 1.0, dt = 1.25e-4;
  const double t_star = v0 / (3 * c.mu);
  const auto run = slide(v0, dt, 1.5 * t_star, c);
  // Tilt of the wall normal over the path: x / R_w <= v0 t* / R_w = 3.3e-6, which changes the
  // normal force and adds a tangential gravity component of that relative size.
  const double kCurvature = 10 * v0 * t_star / kWallRadius;
  // Sliding: v_x(t) = v0 - mu g t (the kicks are exact for a constant force).
  for (const Sample& s : run) {
    if (s.t > 0.9 * t_star) break;
    ASSERT_NEAR(s.vx, v0 - c.mu * s.t, kCurvature) << "t = " << s.t;
    ASSERT_GT(s.vs, c.mu / c.gamma_s);  // still in the Coulomb regime
  }
  // The end of sliding, defined as the first sample with v_s under the Coulomb crossover.
  double t_end = -1;
  for (const Sample& s : run) {
    if (s.vs < c.mu * 1.0 / c.gamma_s) {
      t_end = s.t;
      break;
    }
  }
  // Crossover at v_s = mu m g / gamma_s, i.e. at t* - (mu/gamma_s)/(3 mu g) = t* - 1/(3 gamma_s);
  // the sample grid resolves it to one step.
  const double t_cross = t_star - 1.0 / (3 * c.gamma_s);
  std::printf("sliding ends at t = %.6f (predicted %.6f, t* = %.6f)\n", t_end, t_cross, t_star);
  EXPECT_NEAR(t_end, t_cross, dt);
  // Rolling at exactly 2 v0 / 3.
  const Sample& last = run.back();
  std::printf("final v_x = %.10f (2 v0/3 = %.10f), v_s = %.2e\n", last.vx, 2 * v0 / 3, last.vs);
  EXPECT_NEAR(last.vx, 2 * v0 / 3, kCurvature);
  EXPECT_NEAR(last.vs, 0.0, kCurvature);
}

TEST(TangentialLaw, ViscousRegimeDecaysAtThreeGammaS) {
  const ContactParams c;
  const double dt = 1e-6;  // resolve the decay time 1/(3 gamma_s) = 1.1e-3 tau
  // Start with a slip of 3x the crossover mu g / gamma_s to keep the run short.
  const double v_start = 3 * (c.mu / c.gamma_s);
  const auto run = slide(v_start, dt, 0.02, c);
  // Rate from two samples with v_s in [1e-5, 1e-3], inside the damping regime and far above
  // the slip left by the wall's tilt (g x/R_w / (3 gamma_s) ~ 1e-11).
  const Sample* a = nullptr;
  const Sample* b = nullptr;
  for (const Sample& s : run) {
    if (!a && s.vs < 1e-3) a = &s;
    if (!b && s.vs < 1e-5) b = &s;
  }
  ASSERT_TRUE(a && b);
  const double rate = std::log(a->vs / b->vs) / (b->t - a->t);
  const double expected = 3 * c.gamma_s;
  // The kicks advance v_s by the factor (1 - 3 gamma_s dt) per step: relative rate error
  // (3 gamma_s dt)/2 to first order; bound it by the whole first-order term.
  const double kDiscretisation = expected * dt;
  std::printf("viscous decay rate %.4f (expected %.1f), relative error %.2e\n", rate, expected,
              rate / expected - 1);
  EXPECT_NEAR(rate / expected, 1.0, kDiscretisation);
}

// One step of geometry: a disk resting on the wall and spinning with omega > 0 has
// v_s = R omega > 0, so F_t < 0 along s = (n_y, -n_x) = (1, 0): a force towards -x and a
// torque R F_t < 0 that slows the spin. In the Coulomb regime |F_t| = mu F_n exactly.
TEST(TangentialLaw, SpinningDiskGetsTheCappedForceAndTorque) {
  const ContactParams c;
  Particles p;
  WallGrains w;
  w.add(0.0, -kWallRadius, kWallRadius, WallGroup::kBottom);
  const double xi = 1e-3;
  p.add(0.0, 0.5 - xi, 0.5, 1.0, 0);
  p.omega[0] = 10.0;
  compute_forces_brute_force(c, p, w);
  const double fn = c.kn * std::pow(xi, 1.5);
  // xi is a difference of numbers ~R_w: absolute error ~2 ulp(1e5), relative 2 * 1e5 eps / xi,
  // times 3/2 through xi^{3/2}.
  const double kRounding = 1.5 * 2 * kWallRadius * testing::kEps / xi;
  EXPECT_NEAR(p.fy[0], fn, kRounding * fn);
  EXPECT_NEAR(p.fx[0], -c.mu * fn, kRounding * fn);
  EXPECT_NEAR(p.torque[0], 0.5 * -c.mu * fn, kRounding * fn);
}

}  // namespace
}  // namespace anomdiff::dem
