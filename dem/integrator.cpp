#include "dem/integrator.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace anomdiff::dem {

double half_kick_and_drift(Particles& p,
                           double dt,
                           double gravity,
                           std::span<const double> x0,
                           std::span<const double> y0) {
  const std::size_t n = p.size();
  const HalfKick kick(p, dt, gravity);
  double* x = p.x.data();
  double* y = p.y.data();
  const double* vx = p.vx.data();
  const double* vy = p.vy.data();
  if (x0.size() != n || y0.size() != n) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      kick(i);
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
    }
    return std::numeric_limits<double>::infinity();
  }
  const double* rx = x0.data();
  const double* ry = y0.data();
  double max2 = 0.0;  // max is exact in any order: the result does not depend on the threads
#pragma omp parallel for schedule(static) reduction(max : max2)
  for (std::size_t i = 0; i < n; ++i) {
    kick(i);
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    const double dx = x[i] - rx[i], dy = y[i] - ry[i];
    max2 = std::max(max2, dx * dx + dy * dy);
  }
  return max2;
}

void half_kick(Particles& p, double dt, double gravity) {
  const std::size_t n = p.size();
  const HalfKick kick(p, dt, gravity);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) kick(i);
}

}  // namespace anomdiff::dem
