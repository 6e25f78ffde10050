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
  kExact,     // exact cell averages of the source solution at t0 (nlde/barenblatt.hpp)
  kGaussian,  // a Gaussian of mass `mass` and variance gaussian_variance
  kProfile,   // user points (profile_x, profile_p), linearly interpolated at cell centres
};

// Which variables the solver integrates in.
//  automatic:    self_similar for source-type problems (InitialKind::kExact, zero-flux
//                boundaries), physical otherwise (a Gaussian or a user profile, Dirichlet data)
//  physical:     x and t
//  self_similar: xi = x/(D t)^beta and s = ln t (nlde/self_similar.hpp), where the source
//                solution is stationary: a fixed mesh follows it with O(100) steps at any t
enum class SolveMode { kAutomatic, kPhysical, kSelfSimilar };

// Returns "automatic", "physical" or "self_similar".
[[nodiscard]] const char* to_string(SolveMode mode) noexcept;

struct NldeProblem {
  double nu = 2.0;                  // exponent in dp/dt = D (p^nu)_xx (> 0); q = 2 - nu
  double D = 1.0;                   // diffusivity (> 0)
  double mass = 1.0;                // mass of the exact solution and of a Gaussian start
  double t0 = 1.0;                  // initial time, measured from the point source (> 0)
  std::vector<double> times{10.0};  // output times, increasing, > t0
  InitialKind initial = InitialKind::kExact;
  double gaussian_variance = 0.0;  // 0: the exact solution's variance at t0 (its sigma^2 if
                                   // that is infinite)
  std::vector<double> profile_x;   // strictly increasing
  std::vector<double> profile_p;   // >= 0, finite
  int cells = 400;                 // cells (on the half line when half_line)
  std::optional<MeshKind> mesh;    // default: sinh for nu < 1, uniform otherwise
  double half_width = 0.0;         // 0: from the exact solution at the last time (below)
  double sinh_width = 0.0;         // 0: sigma(t0) of the exact solution
  double tail_fraction = 1e-9;     // nu <= 1: the domain leaves out this fraction of the mass
  // 1/3 < nu < 1: the domain also changes <x^2> by at most this (relative; docs/nlde.md
  // "Truncated domain"). 0 (the default): the tail-mass rule alone, which is what the profile's
  // L1 accuracy needs (the moment rule widens the domain ~400x at T = 1000 for nu = 0.5 and
  // doubles the L1 error at fixed cells); set it (CLI --gamma: 1e-6) when <x^2> or gamma is
  // wanted.
  double moment_bias = 0.0;
  double front_margin = 1.1;  // nu > 1: half width = front_margin * front(last time)
  // Self-similar mode, nu > 1, uniform mesh, default half width: the half width is adjusted
  // (by less than a cell) so that a face lies on the stationary front xi_f. The front cell
  // then holds no part of the front, which removes the front's error (for nu = 2 the exact
  // cell averages are a discrete steady state; docs/nlde.md "Front-aligned faces").
  bool align_front = true;
  bool half_line = false;  // solve on [0, L] with symmetry at 0 (even data)
  SolveMode mode = SolveMode::kAutomatic;
  // Spatial order of the returned profile: 2, the finite-volume scheme on `cells`; 4, Richardson
  // extrapolation (4 P_2N - P_N)/3 of the solutions on `cells` and on the nested mesh of
  // 2 * cells, returned on `cells` (nu <= 1, where the solution is smooth; nlde_solve.hpp).
  int order = 2;
  Boundary left;  // zero flux by default
  Boundary right;
};

// Throws InvalidParameter naming the field (nu <= 0, D <= 0, a time <= t0, cells < 3, a
// non-finite number, a profile that is negative, NaN or has x not increasing, order not 2 or
// 4, order 4 with nu > 1, self-similar mode with Dirichlet data, ...).
void validate(const NldeProblem& problem);

// The mode `problem.mode` resolves to: true when the solver works in xi and s = ln t.
[[nodiscard]] bool uses_self_similar(const NldeProblem& problem) noexcept;

// The mesh the solver will use (x for the physical mode, xi for the self-similar one), with
// the defaults filled in.
[[nodiscard]] MeshSpec resolve_mesh(const NldeProblem& problem);

}  // namespace anomdiff::nlde
