// The finite-volume semi-discretisation of dp/dt = D d^2(p^nu)/dx^2 + beta d(x p)/dx + S(x, t)
// (beta = 0: the NLDE itself; beta = 1/(nu+1), D = 1: the self-similar form, see
// nlde/self_similar.hpp). A pure function of the cell averages p_i, no SUNDIALS types.
//
// Conservative form dp_i/dt = -(F_{i+1/2} - F_{i-1/2})/h_i + S(c_i, t), with face fluxes
//
//   F_{i-1/2} = -D (u_i - u_{i-1})/(c_i - c_{i-1}) + v_{i-1/2} p_upwind,   u = [p]_+^nu,
//   v_{i-1/2} = -beta f_{i-1/2},  p_upwind = p_{i-1} if v > 0 else p_i,
//
// second order for the diffusion on smooth meshes (supraconvergence of the cell-centred
// scheme), first order and monotone for the drift (upwind: no undershoots). Boundary faces:
// zero flux (F = 0, mass conserved to rounding) or Dirichlet u_b = p_b^nu at the face, half a
// cell from the centre; a half-line mesh has the symmetry condition F = 0 at x = 0.
//
// [p]_+ = max(p, 0): an undershoot below 0 (the time integrator's, ahead of a porous-medium
// front) never makes p^nu NaN. The analytic Jacobian is tridiagonal, with du/dp = nu p^(nu-1)
// for p > 0 and 0 for p <= 0 (consistent with [p]_+; its columns weighted by h_i sum to zero
// with zero-flux boundaries, so Newton corrections preserve the mass).
#pragma once

#include <functional>
#include <span>

#include "nlde/grid.hpp"

namespace anomdiff::nlde {

enum class BoundaryKind { kZeroFlux, kDirichlet };

// How a face flux is formed.
//  difference:    F = -D (u_r - u_l)/d + v p_upwind  (above; the default)
//  gradient_flow: F = -m (mu_r - mu_l)/d,  mu = D h'(p) + drift x^2/2,  p h''(p) = u'(p),
//    the Wasserstein gradient-flow form of the same equation, with the mobility m
//    - nu <= 1: the mean m = (u_r - u_l)/(h'(p_r) - h'(p_l)) (the logarithmic mean at nu = 1,
//      as in Scharfetter-Gummel-type schemes), so F = -D (u_r - u_l)/d - m drift (c_r+c_l)/2;
//      m -> 0 continuously as either side -> 0, so an empty cell only receives diffusive mass;
//    - nu > 1: upwinded, m = p_l if mu_r <= mu_l else p_r (Bailo, Carrillo & Hu 2020), which
//      is continuous in p at p = 0 and never draws mass out of an empty cell.
//    Both are well balanced: a state with mu_i = const on the positive cells has zero flux,
//    so the exact Barenblatt profile sampled at the cell centres is a discrete steady state
//    (second-order accurate, unlike a first-order upwind drift). Zero-flux boundaries only.
enum class FluxForm { kDifference, kGradientFlow };

struct Boundary {
  BoundaryKind kind = BoundaryKind::kZeroFlux;
  double value = 0.0;  // p at the boundary face, for dirichlet (>= 0)
};

struct MolEquation {
  double nu = 1.0;     // exponent of p^nu (> 0)
  double D = 1.0;      // diffusivity (> 0)
  double drift = 0.0;  // beta of the drift beta d(x p)/dx (>= 0; self-similar mode)
  FluxForm flux = FluxForm::kDifference;
  Boundary left;  // ignored (symmetry) on a half-line grid
  Boundary right;
  // Optional source S(x, t), sampled at the cell centres (manufactured solutions).
  std::function<double(double x, double t)> source;
};

// Throws InvalidParameter naming the bad field.
void validate(const MolEquation& equation);

// The tridiagonal Jacobian d(dp_i/dt)/dp_j: lower[i] = J(i, i-1) (lower[0] unused),
// diagonal[i] = J(i, i), upper[i] = J(i, i+1) (upper[N-1] unused).
struct Tridiagonal {
  std::span<double> lower;
  std::span<double> diagonal;
  std::span<double> upper;
};

// dp/dt for cell averages p on `grid` at time t. Spans must have grid.cells() entries.
// noexcept unless the user's source throws (the solver's callback catches that).
void mol_rhs(const MolEquation& equation,
             const Grid& grid,
             double t,
             std::span<const double> p,
             std::span<double> dpdt);

void mol_jacobian(const MolEquation& equation,
                  const Grid& grid,
                  std::span<const double> p,
                  Tridiagonal jacobian) noexcept;

}  // namespace anomdiff::nlde
