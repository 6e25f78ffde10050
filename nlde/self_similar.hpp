// The self-similar form of dp/dt = D (p^nu)_xx. With lambda(t) = (D t)^beta, beta = 1/(nu+1),
//
//   xi = x/lambda(t),  s = ln t,  P(xi, s) = lambda(t) p(x, t),
//
// the equation becomes autonomous and free of D (docs/nlde.md, "Self-similar mode"):
//
//   dP/ds = (P^nu)_xixi + beta (xi P)_xi,
//
// whose stationary solution of mass M is the exact profile at D t = 1, i.e.
// density(Barenblatt(nu, 1, M), xi, 1). Steady in s, it can be followed to t = 1e8 t0 on a
// fixed grid. It is discretised in the gradient-flow form of nlde/mol_rhs.hpp
// (FluxForm::kGradientFlow: J = -P_up d/dxi (h'(P) + beta xi^2/2) with the mobility upwinded),
// which keeps P >= 0 (no undershoots: a central drift flux would create them at a
// porous-medium front) and whose steady state is the exact profile at the cell centres.
#pragma once

#include <cmath>

#include "nlde/mol_rhs.hpp"

namespace anomdiff::nlde {

// The MolEquation of the self-similar form (D = 1, drift = beta, gradient-flow flux, zero-flux
// boundaries).
[[nodiscard]] inline MolEquation self_similar_equation(double nu) {
  MolEquation e;
  e.nu = nu;
  e.D = 1.0;
  e.drift = 1.0 / (nu + 1.0);
  e.flux = FluxForm::kGradientFlow;
  return e;
}

// lambda(t) = (D t)^beta.
[[nodiscard]] inline double similarity_length(double nu, double D, double t) {
  return std::pow(D * t, 1.0 / (nu + 1.0));
}

}  // namespace anomdiff::nlde
