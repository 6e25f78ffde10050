#include "dem/integrator.hpp"

#include <cstddef>

namespace anomdiff::dem {

void half_kick_and_drift(Particles& p, double dt, double gravity) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  double* x = p.x.data();
  double* y = p.y.data();
  double* vx = p.vx.data();
  double* vy = p.vy.data();
  double* om = p.omega.data();
  const double* fx = p.fx.data();
  const double* fy = p.fy.data();
  const double* tq = p.torque.data();
  const double* im = p.inv_mass.data();
  const double* ii = p.inv_inertia.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += h * (fx[i] * im[i]);
    vy[i] += h * (fy[i] * im[i] - gravity);
    om[i] += h * (tq[i] * ii[i]);
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
  }
}

void half_kick(Particles& p, double dt, double gravity) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  double* vx = p.vx.data();
  double* vy = p.vy.data();
  double* om = p.omega.data();
  const double* fx = p.fx.data();
  const double* fy = p.fy.data();
  const double* tq = p.torque.data();
  const double* im = p.inv_mass.data();
  const double* ii = p.inv_inertia.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += h * (fx[i] * im[i]);
    vy[i] += h * (fy[i] * im[i] - gravity);
    om[i] += h * (tq[i] * ii[i]);
  }
}

}  // namespace anomdiff::dem
