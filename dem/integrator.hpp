// Velocity Verlet with rotation, as two half-steps around the force evaluation (the HOOMD
// IntegrationMethodTwoStep contract). With a = F/m - g e_y and alpha = T/I:
//
//   half_kick_and_drift:  v += a(t) dt/2;  omega += alpha(t) dt/2;  x += v dt
//   (Simulation computes F(t + dt) from x(t + dt), v(t + dt/2), omega(t + dt/2))
//   half_kick:            v += a(t + dt) dt/2;  omega += alpha(t + dt) dt/2
//
// The velocity-dependent damping forces are evaluated at the half-step velocities, as in
// LAMMPS fix nve/sphere; this is second order for conservative forces (the order is measured
// in tests/dem/integrator_test.cpp). Disks carry no orientation angle: nothing depends on it.
#pragma once

#include "dem/particles.hpp"

namespace anomdiff::dem {

void half_kick_and_drift(Particles& p, double dt, double gravity);
void half_kick(Particles& p, double dt, double gravity);

}  // namespace anomdiff::dem
