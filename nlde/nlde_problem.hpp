// A whole NLDE problem as a user states it: the equation, the times, the initial data, the mesh
// and the mode, each with a default, so that a user who gives only nu, D, t0 and t gets an
// accurate answer (the domain and mesh then follow from the exact solution at the last time).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nlde/grid.hpp"
#include "nlde/mol_rhs.hpp"

namespace anomdiff::nlde {

enum class InitialKind {
  exact,     // exact cell averages of the source solution at t0 (nlde/barenblatt.hpp)
  gaussian,  // a Gaussian of mass `mass` and variance gaussian_variance
  profile,   // user points (profile_x, profile_p), linearly interpolated at cell centres
};

struct NldeProblem {
  double nu = 2.0;                  // exponent in dp/dt = D (p^nu)_xx (> 0); q = 2 - nu
  double D = 1.0;                   // diffusivity (> 0)
  double mass = 1.0;                // mass of the exact solution and of a Gaussian start
  double t0 = 1.0;                  // initial time, measured from the point source (> 0)
  std::vector<double> times{10.0};  // output times, increasing, > t0
  InitialKind initial = InitialKind::exact;
  double gaussian_variance = 0.0;  // 0: the exact solution's variance at t0 (its sigma^2 if
                                   // that is infinite)
  std::vector<double> profile_x;   // strictly increasing
  std::vector<double> profile_p;   // >= 0, finite
  int cells = 400;                 // cells (on the half line when half_line)
  std::optional<MeshKind> mesh;    // default: sinh for nu < 1, uniform otherwise
  double half_width = 0.0;         // 0: from the exact solution at the last time (below)
  double sinh_width = 0.0;         // 0: sigma(t0) of the exact solution
  double tail_fraction = 1e-9;     // nu <= 1: the domain leaves out this fraction of the mass
  double moment_bias = 1e-6;       // 1/3 < nu < 1: ... and changes <x^2> by at most this
                                   // (relative; docs/nlde.md "Truncated domain"); 0: off
  double front_margin = 1.1;       // nu > 1: half width = front_margin * front(last time)
  bool half_line = false;          // solve on [0, L] with symmetry at 0 (even data)
  bool self_similar = false;       // solve in xi = x/(D t)^beta, s = ln t (nlde/self_similar.hpp)
  Boundary left;                   // zero flux by default
  Boundary right;
};

// Throws InvalidParameter naming the field (nu <= 0, D <= 0, a time <= t0, cells < 3, a
// non-finite number, a profile that is negative, NaN or has x not increasing, ...).
void validate(const NldeProblem& problem);

// The mesh the solver will use (x for the physical mode, xi for the self-similar one), with
// the defaults filled in.
[[nodiscard]] MeshSpec resolve_mesh(const NldeProblem& problem);

}  // namespace anomdiff::nlde
