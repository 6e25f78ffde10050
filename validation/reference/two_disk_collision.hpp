// The two-disk head-on collision, computed twice: by the simulator (dem::System: neighbour
// list, contact kernel, velocity Verlet) and by an independent integration of the same contact
// ODE in the relative coordinate,
//   m* xi'' = -F_n(xi, v_n = -xi'),  F_n = k_n xi^{3/2} + gamma_n xi',  m* = m/2,
// (clamped at 0 with ContactParams::clamp_normal_force) with GSL's rk8pd at rtol 1e-12 and the
// end of the contact located by bisection. Under Eq. (1) as printed the attractive tail can
// hold the disks together: a contact that has not ended after kMaxContactTime is "stuck"
// (separated = false, restitution 0, contact_time = kMaxContactTime).
// Shared by tests/dem/collision_test.cpp and the V&V report (validation/cases/dem_verification).
#pragma once

#include "dem/params.hpp"

namespace anomdiff::validation {

// 50 Hertz contact times at the slowest speed the checks use (t_c = 0.02 tau at 2 d/tau): a
// contact still on then has come to rest (the damping time m*/gamma_n is 0.005 tau).
inline constexpr double kMaxContactTime = 1.0;  // [tau]

struct CollisionOutcome {
  double contact_time = 0.0;
  double restitution = 0.0;
  double max_energy_error = 0.0;  // max |E(t) - E(0)| / E(0) during the contact (simulator only)
  bool separated = true;          // false: still in contact after kMaxContactTime
};

// Unit disks (d = m = 1) meeting at relative speed v0. Throws std::runtime_error if GSL fails.
[[nodiscard]] CollisionOutcome contact_ode_collision(const dem::ContactParams& c, double v0);

// The simulator: disks touching at x = -/+ 0.5, velocities +/- v0/2, no gravity, step dt; the
// contact end by linear interpolation of xi(t) between the last two steps.
[[nodiscard]] CollisionOutcome simulated_collision(const dem::ContactParams& c,
                                                   double v0,
                                                   double dt);

}  // namespace anomdiff::validation
