#include "dem/integrator.hpp"

#include <cstddef>

namespace anomdiff::dem {

void half_kick_and_drift(Particles& p, double dt, double gravity) {
  const std::size_t n = p.size();
  const HalfKick kick(p, dt, gravity);
  double* x = p.x.data();
  double* y = p.y.data();
  const double* vx = p.vx.data();
  const double* vy = p.vy.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    kick(i);
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
  }
}

void half_kick(Particles& p, double dt, double gravity) {
  const std::size_t n = p.size();
  const HalfKick kick(p, dt, gravity);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) kick(i);
}

}  // namespace anomdiff::dem
