// Grain state as a struct of arrays: the pair loop streams x, y, vx, vy, omega, radius and
// writes fx, fy, torque, each contiguous. Mobile grains and fixed wall grains are kept apart:
// walls never move, so they need no velocity, force or integration.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace anomdiff::dem {

struct Particles {
  std::vector<double> x, y;         // centre [d]
  std::vector<double> vx, vy;       // velocity [d/tau]
  std::vector<double> omega;        // angular velocity, z component [1/tau]
  std::vector<double> fx, fy;       // contact force (gravity is added by the integrator) [m g]
  std::vector<double> torque;       // contact torque, z component [m g d]
  std::vector<double> radius;       // [d]
  std::vector<double> inv_mass;     // [1/m]
  std::vector<double> inv_inertia;  // 1 / (m R^2 / 2), uniform disk [1/(m d^2)]
  std::vector<std::int64_t> id;     // track id; a reinserted grain gets a new one

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
  // Appends a grain at rest. Mass m = density * (2R)^2 (m = 1 for d = 1), I = m R^2 / 2.
  void add(double px, double py, double r, double density, std::int64_t track_id);
  // Removes grain i by moving the last grain into its slot (order stays deterministic).
  void swap_remove(std::size_t i);
};

// Where a wall grain belongs; the orifice plug and the hopper are removed when the outlet opens.
enum class WallGroup : std::uint8_t { kBottom = 0, kSide = 1, kPlug = 2, kHopper = 3 };

struct WallGrains {
  std::vector<double> x, y, radius;
  std::vector<WallGroup> group;

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
  void add(double px, double py, double r, WallGroup g);
  // Keeps the grains for which keep(group) is true, in their order.
  template <class Keep>
  void keep_if(Keep keep) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < size(); ++k) {
      if (!keep(group[k])) continue;
      x[n] = x[k];
      y[n] = y[k];
      radius[n] = radius[k];
      group[n] = group[k];
      ++n;
    }
    x.resize(n);
    y.resize(n);
    radius.resize(n);
    group.resize(n);
  }
};

}  // namespace anomdiff::dem
