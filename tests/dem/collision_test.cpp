// Two-disk head-on collision. Reference: the same contact ODE in the relative coordinate,
//   m* xi'' = -F_n(xi, v_n = -xi'),  F_n = max(k_n xi^{3/2} + gamma_n xi', 0),  m* = m/2,
// integrated independently with GSL's rk8pd at rtol 1e-12, the end of the contact located by
// bisection. The simulator (dem::System: cell list, kernel, velocity Verlet) must reproduce the
// contact time and the restitution coefficient to within its time-discretisation error.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dem/system.hpp"

namespace anomdiff::dem {
namespace {

struct Outcome {
  double contact_time;
  double restitution;
  double max_energy_error;  // max |E(t) - E(0)| / E(0) during the contact (damping off)
};

struct OdeParams {
  ContactParams c;
  double m_eff;
};

int rhs(double /*t*/, const double y[], double dydt[], void* params) {
  const auto* p = static_cast<const OdeParams*>(params);
  const double xi = y[0], xidot = y[1];
  double f = 0.0;
  if (xi > 0.0) {
    f = p->c.kn * xi * std::sqrt(xi) + p->c.gamma_n * xidot;
    if (!p->c.allow_attractive) f = std::max(f, 0.0);
  }
  dydt[0] = xidot;
  dydt[1] = -f / p->m_eff;
  return GSL_SUCCESS;
}

// GSL reference: xi(0) = 0, xi'(0) = v0; the contact ends at the first xi = 0 after t = 0.
Outcome reference(const ContactParams& c, double v0) {
  OdeParams params{c, 0.5};
  gsl_odeiv2_system sys{rhs, nullptr, 2, &params};
  auto integrate = [&](double t_end, double y[2]) {
    gsl_odeiv2_driver* d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-7, 1e-12, 1e-12);
    y[0] = 0.0;
    y[1] = v0;
    double t = 0.0;
    const int status = gsl_odeiv2_driver_apply(d, &t, t_end, y);
    gsl_odeiv2_driver_free(d);
    if (status != GSL_SUCCESS) throw std::runtime_error("GSL ODE failed");
  };
  // March until xi < 0, then bisect on the end time.
  double y[2];
  double lo = 1e-6, hi = lo;
  for (;; hi += 1e-3) {
    integrate(hi, y);
    if (y[0] < 0.0) break;
    lo = hi;
  }
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    integrate(mid, y);
    (y[0] > 0.0 ? lo : hi) = mid;
  }
  integrate(hi, y);
  return {hi, -y[1] / v0, 0.0};
}

// The simulator: disks at x = -/+ 0.5 (touching), velocities +/- v0/2, no gravity.
Outcome simulate(const ContactParams& c, double v0, double dt) {
  System s;
  s.contact = c;
  s.dt = dt;
  s.gravity = 0.0;
  s.particles.add(-0.5, 0.0, 0.5, 1.0, 0);
  s.particles.add(0.5, 0.0, 0.5, 1.0, 1);
  s.particles.vx = {0.5 * v0, -0.5 * v0};
  s.refresh_forces();
  const double e0 = s.kinetic_energy();
  double max_err = 0.0;
  double t = 0.0, xi_prev = 0.0;
  for (long step = 0; step < 10'000'000; ++step) {
    s.step();
    t += dt;
    const double xi = 1.0 - (s.particles.x[1] - s.particles.x[0]);
    const double e = s.kinetic_energy() + elastic_energy(c, s.particles, s.walls);
    max_err = std::max(max_err, std::fabs(e - e0) / e0);
    if (xi <= 0.0) {
      const double t_end = t - dt * (-xi) / (xi_prev - xi);  // linear interpolation of xi(t)
      const double v_rel = s.particles.vx[1] - s.particles.vx[0];
      return {t_end, v_rel / v0, max_err};
    }
    xi_prev = xi;
  }
  throw std::runtime_error("collision did not end");
}

constexpr double kPaperDt = 1.25e-4;

// With damping, the damping force is evaluated at the half-step velocity (dem/integrator.hpp),
// a first-order error. The test measures the order from dt and dt/2 (expected 1), bounds the
// relative error at the paper's dt by one step's relative damping increment
// h = gamma_n dt / m* = 0.025, and checks that the Richardson extrapolation 2 X(dt/2) - X(dt)
// leaves only the second-order residual, relative size h^2.
TEST(TwoDiskCollision, MatchesTheContactOdeWithDamping) {
  const ContactParams c;  // paper values
  const double h = c.gamma_n * kPaperDt / 0.5;
  const double kFirstOrderBound = h;       // relative error at the paper's dt
  const double kSecondOrderBound = h * h;  // relative residual after Richardson extrapolation
  constexpr double kOrderTolerance = 0.1;  // the O(h^2) correction shifts the order by ~h
  for (double v0 : {0.5, 2.0, 8.0}) {
    const Outcome ref = reference(c, v0);
    const Outcome a = simulate(c, v0, kPaperDt);
    const Outcome b = simulate(c, v0, kPaperDt / 2);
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

// With damping off the contact is elastic: e = 1, and velocity Verlet's energy error during
// the contact shrinks as dt^2 (measured order, expected 2).
TEST(TwoDiskCollision, ConservesEnergyToSecondOrderWithoutDamping) {
  ContactParams c;
  c.gamma_n = 0.0;
  c.gamma_s = 0.0;
  const double v0 = 2.0;
  const Outcome ref = reference(c, v0);
  double prev = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double dt = kPaperDt / (1 << k);
    const Outcome o = simulate(c, v0, dt);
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
