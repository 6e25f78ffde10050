// The two-disk head-on collision, computed twice: by the simulator (dem::System: neighbour
// list, contact kernel, velocity Verlet) and by an independent integration of the same contact
// ODE in the relative coordinate,
//   m* xi'' = -F_n(xi, v_n = -xi'),  F_n = max(k_n xi^{3/2} + gamma_n xi', 0),  m* = m/2,
// with GSL's rk8pd at rtol 1e-12 and the end of the contact located by bisection.
// Shared by tests/dem/collision_test.cpp and the V&V report (validation/cases/dem_verification).
#pragma once

#include "dem/params.hpp"

namespace anomdiff::validation {

struct CollisionOutcome {
  double contact_time = 0.0;
  double restitution = 0.0;
  double max_energy_error = 0.0;  // max |E(t) - E(0)| / E(0) during the contact (simulator only)
};

// Unit disks (d = m = 1) meeting at relative speed v0. Throws std::runtime_error if GSL fails.
[[nodiscard]] CollisionOutcome contact_ode_collision(const dem::ContactParams& c, double v0);

// The simulator: disks touching at x = -/+ 0.5, velocities +/- v0/2, no gravity, step dt; the
// contact end by linear interpolation of xi(t) between the last two steps.
[[nodiscard]] CollisionOutcome simulated_collision(const dem::ContactParams& c,
                                                   double v0,
                                                   double dt);

}  // namespace anomdiff::validation
