// Velocity Verlet with rotation, as two half-steps around the force evaluation (the HOOMD
// IntegrationMethodTwoStep contract). With a = F/m - g e_y and alpha = T/I:
//
//   half_kick_and_drift:  v += a(t) dt/2;  omega += alpha(t) dt/2;  x += v dt
//   (Simulation computes F(t + dt) from x(t + dt), v(t + dt/2), omega(t + dt/2))
//   half_kick:            v += a(t + dt) dt/2;  omega += alpha(t + dt) dt/2
//
// The velocity-dependent damping forces are evaluated at the half-step velocities, as in
// LAMMPS fix nve/sphere; this is second order for conservative forces (the order is measured
// in tests/dem/collision_test.cpp, ConservesEnergyToSecondOrderWithoutDamping). Disks carry no
// orientation angle: nothing depends on it.
//
// HalfKick is the second half-step of one grain, or of a block of grains at vector width.
// half_kick() runs it over all grains; the step of System::kick runs it as the finish action of
// the pair loop (dem/pair_loop.hpp), on each block of grains right after the block's forces are
// summed, so that the forces and the kick take one pass.
#pragma once

#include <cstddef>
#include <span>

#include "dem/drift_pass.hpp"
#include "dem/particles.hpp"

namespace anomdiff::dem {

// The arrays of p that the passes of dem/drift_pass.hpp work on; the list's positions (x0, y0)
// only when they hold one position per grain (else the drift measures no displacement).
[[nodiscard]] inline DriftArrays drift_arrays(Particles& p,
                                              std::span<const double> x0 = {},
                                              std::span<const double> y0 = {}) noexcept {
  const bool measure = x0.size() == p.size() && y0.size() == p.size();
  return {p.x.data(),
          p.y.data(),
          p.vx.data(),
          p.vy.data(),
          p.omega.data(),
          p.fx.data(),
          p.fy.data(),
          p.torque.data(),
          p.inv_mass.data(),
          p.inv_inertia.data(),
          measure ? x0.data() : nullptr,
          measure ? y0.data() : nullptr};
}

class HalfKick {
 public:
  HalfKick(Particles& p, double dt, double gravity) noexcept
      : a_(drift_arrays(p)), h_(0.5 * dt), gravity_(gravity) {}
  // v += a dt/2, omega += alpha dt/2 for grain i, with a = F/m - g e_y and alpha = T/I.
  void operator()(std::size_t i) const noexcept {
    a_.vx[i] += h_ * (a_.fx[i] * a_.inv_mass[i]);
    a_.vy[i] += h_ * (a_.fy[i] * a_.inv_mass[i] - gravity_);
    a_.omega[i] += h_ * (a_.torque[i] * a_.inv_inertia[i]);
  }
  // The same for grains [begin, end), as many at a time as the CPU's vector unit holds
  // (dem/drift_pass.hpp: the same IEEE operations in each lane, so the same bits).
  // (`thread`: the pair loop's, unused.)
  void operator()(std::size_t begin, std::size_t end, std::size_t /*thread*/ = 0) const noexcept {
    half_kick_grains(a_, begin, end, h_, gravity_);
  }

 private:
  DriftArrays a_;
  double h_, gravity_;
};

// A grain's position and velocity at one moment.
struct GrainMotion {
  double x, y, vx, vy;
};

// A block form of HalfKick followed by the next step's half kick and drift (System::kick with
// then_drift): the finish action of the pair loop for a caller that does not look at the
// grains between the two. Each thread's DriftExtent (the largest squared displacement from
// (x0, y0), the lowest height) goes to extents[thread * stride], combined with what is there.
class KickThenDrift {
 public:
  KickThenDrift(Particles& p,
                double dt,
                double gravity,
                std::span<const double> x0,
                std::span<const double> y0,
                DriftExtent* extents,
                std::size_t stride) noexcept
      : a_(drift_arrays(p, x0, y0)),
        dt_(dt),
        gravity_(gravity),
        extents_(extents),
        stride_(stride) {}
  // Also records, for each grain watched[k] (ascending), its motion between the kick and the
  // drift in after_kick[k]: what a caller that looks at a few grains there would have seen.
  void watch(std::span<const int> watched, GrainMotion* after_kick) noexcept {
    watched_ = watched;
    after_kick_ = after_kick;
  }
  // Whether the drift measures displacements (x0, y0 hold one position per grain).
  [[nodiscard]] bool measures() const noexcept { return a_.x0 != nullptr; }
  // The block [begin, end) on the pair loop's thread `thread` (whose DriftExtent it extends).
  void operator()(std::size_t begin, std::size_t end, std::size_t thread) const noexcept;

 private:
  DriftArrays a_;
  double dt_, gravity_;
  DriftExtent* extents_;
  std::size_t stride_;
  std::span<const int> watched_;
  GrainMotion* after_kick_ = nullptr;
};

// Returns the largest squared displacement of a grain from (x0[i], y0[i]) after the drift (the
// neighbour list's positions at its build: the list check of dem/neighbor_list.hpp folded into
// the drift's pass), or +inf when x0 does not hold one position per grain; and the lowest
// height after the drift (dem/drift_pass.hpp DriftExtent: the silo's exit check).
DriftExtent half_kick_and_drift(Particles& p,
                                double dt,
                                double gravity,
                                std::span<const double> x0 = {},
                                std::span<const double> y0 = {});
void half_kick(Particles& p, double dt, double gravity);

}  // namespace anomdiff::dem
