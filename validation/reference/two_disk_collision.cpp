#include "validation/reference/two_disk_collision.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/forces.hpp"
#include "dem/system.hpp"

namespace anomdiff::validation {

namespace {

struct OdeParams {
  dem::ContactParams c;
  double m_eff;
};

int rhs(double /*t*/, const double y[], double dydt[], void* params) {
  const auto* p = static_cast<const OdeParams*>(params);
  const double xi = y[0], xidot = y[1];
  double f = 0.0;
  if (xi > 0.0) {
    f = p->c.kn * xi * std::sqrt(xi) + p->c.gamma_n * xidot;
    if (p->c.clamp_normal_force) f = std::max(f, 0.0);
  }
  dydt[0] = xidot;
  dydt[1] = -f / p->m_eff;
  return GSL_SUCCESS;
}

}  // namespace

CollisionOutcome contact_ode_collision(const dem::ContactParams& c, double v0) {
  OdeParams params{c, 0.5};
  gsl_odeiv2_system sys{rhs, nullptr, 2, &params};
  // xi(0) = 0, xi'(0) = v0, integrated afresh from t = 0 to each end time.
  auto integrate = [&](double t_end, double y[2]) {
    gsl_odeiv2_driver* d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-7, 1e-12, 1e-12);
    y[0] = 0.0;
    y[1] = v0;
    double t = 0.0;
    const int status = gsl_odeiv2_driver_apply(d, &t, t_end, y);
    gsl_odeiv2_driver_free(d);
    if (status != GSL_SUCCESS) throw std::runtime_error("contact_ode_collision: GSL ODE failed");
  };
  // March in steps of 1e-3 tau (one continued integration) until xi < 0, then bisect on the
  // end time, each bisection point integrated afresh from t = 0.
  double y[2] = {0.0, v0};
  double lo = 1e-6, hi = lo;
  {
    gsl_odeiv2_driver* d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-7, 1e-12, 1e-12);
    double t = 0.0;
    for (;; hi += 1e-3) {
      if (hi > kMaxContactTime) {
        gsl_odeiv2_driver_free(d);
        return {kMaxContactTime, 0.0, 0.0, false};
      }
      if (gsl_odeiv2_driver_apply(d, &t, hi, y) != GSL_SUCCESS) {
        gsl_odeiv2_driver_free(d);
        throw std::runtime_error("contact_ode_collision: GSL ODE failed");
      }
      if (y[0] < 0.0) break;
      lo = hi;
    }
    gsl_odeiv2_driver_free(d);
  }
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    integrate(mid, y);
    (y[0] > 0.0 ? lo : hi) = mid;
  }
  integrate(hi, y);
  return {hi, -y[1] / v0, 0.0};
}

CollisionOutcome simulated_collision(const dem::ContactParams& c, double v0, double dt) {
  dem::System s;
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
  const long max_steps = std::lround(kMaxContactTime / dt);
  for (long step = 0; step < max_steps; ++step) {
    s.step();
    t += dt;
    const double xi = 1.0 - (s.particles.x[1] - s.particles.x[0]);
    const double e = s.kinetic_energy() + dem::elastic_energy(c, s.particles, s.walls);
    max_err = std::max(max_err, std::fabs(e - e0) / e0);
    if (xi <= 0.0) {
      const double t_end = t - dt * (-xi) / (xi_prev - xi);  // linear interpolation of xi(t)
      const double v_rel = s.particles.vx[1] - s.particles.vx[0];
      return {t_end, v_rel / v0, max_err};
    }
    xi_prev = xi;
  }
  return {kMaxContactTime, 0.0, max_err, false};
}

}  // namespace anomdiff::validation
