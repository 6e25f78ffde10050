// The first half kick and the drift of dem/integrator.hpp over a range of grains, as many grains
// at a time as the CPU's widest vector unit holds (Google Highway's run-time dispatch, as the
// pair pass, dem/pair_pass.hpp). Each lane does the scalar IEEE operations of HalfKick and the
// drift in their order (no fused multiply-adds: -ffp-contract=off), so the state is bit for bit
// the scalar loop's on every target (tests/dem/drift_pass_test.cpp checks each target;
// force_pair_pass_target of dem/pair_pass.hpp restricts this dispatch too).
#pragma once

#include <cstddef>

namespace anomdiff::dem {

struct DriftArrays {
  double *x, *y, *vx, *vy, *omega;
  const double *fx, *fy, *torque, *inv_mass, *inv_inertia;
  // The neighbour list's positions at its build, or null: then no displacement is measured.
  const double *x0, *y0;
};

// v += h (F/m - g e_y), omega += h T/I for grains [begin, end): HalfKick's operations, as
// many grains at a time as the vector unit holds (x, y, x0, y0 are not used).
void half_kick_grains(
    const DriftArrays& a, std::size_t begin, std::size_t end, double h, double gravity);

// v += h (F/m - g e_y), omega += h T/I, then x += dt v, for grains [begin, end); returns the
// largest squared displacement from (x0, y0) after the drift (0 without x0, or for no grains).
double drift_grains(
    const DriftArrays& a, std::size_t begin, std::size_t end, double dt, double h, double gravity);

}  // namespace anomdiff::dem
