#include "dem/particles.hpp"

namespace anomdiff::dem {

void Particles::add(double px, double py, double r, double density, std::int64_t track_id) {
  const double mass = density * 4.0 * r * r;  // proportional to the disk area, m(d = 1) = 1
  x.push_back(px);
  y.push_back(py);
  vx.push_back(0.0);
  vy.push_back(0.0);
  omega.push_back(0.0);
  fx.push_back(0.0);
  fy.push_back(0.0);
  torque.push_back(0.0);
  radius.push_back(r);
  inv_mass.push_back(1.0 / mass);
  inv_inertia.push_back(2.0 / (mass * r * r));
  id.push_back(track_id);
}

void Particles::swap_remove(std::size_t i) {
  const std::size_t last = size() - 1;
  auto move = [&](auto& v) {
    v[i] = v[last];
    v.pop_back();
  };
  move(x);
  move(y);
  move(vx);
  move(vy);
  move(omega);
  move(fx);
  move(fy);
  move(torque);
  move(radius);
  move(inv_mass);
  move(inv_inertia);
  move(id);
}

void WallGrains::add(double px, double py, double r, WallGroup g) {
  x.push_back(px);
  y.push_back(py);
  radius.push_back(r);
  group.push_back(g);
}

}  // namespace anomdiff::dem
