// A manufactured solution of the NLDE with a source, for order-of-accuracy checks that need
// no exact solution of the unforced equation (porous-medium exponents included):
//   p = 1 + a e^(-t) cos(pi x) on [-1, 1]: smooth, positive, zero flux at x = +-1,
//   S = p_t - D (p^nu)_xx,  (p^nu)_xx = nu (nu-1) p^(nu-2) p_x^2 + nu p^(nu-1) p_xx.
// Shared by tests/nlde/nlde_convergence_test.cpp and the V&V report.
#pragma once

#include <vector>

#include "nlde/grid.hpp"

namespace anomdiff::nlde {

struct CosineManufacturedSolution {
  double nu = 1.0;
  double D = 0.5;
  double a = 0.5;
  [[nodiscard]] double p(double x, double t) const;
  [[nodiscard]] double source(double x, double t) const;
  // Exact cell average over [lo, hi].
  [[nodiscard]] double average(double lo, double hi, double t) const;
};

// L1 errors against the exact cell averages at t = 1, from exact averages at t = 0, with
// CVODE at rtol 1e-11 (time error far below the finest spatial error), on meshes of `cells`
// cells of kind `mesh` over [-1, 1]; order 4: each Richardson-extrapolated from the solutions
// on n and 2n cells (nlde/richardson.hpp). Throws NumericalFailure if a solve fails,
// InvalidParameter for an order other than 2 or 4.
[[nodiscard]] std::vector<double> manufactured_l1_errors(const CosineManufacturedSolution& m,
                                                         MeshKind mesh,
                                                         const std::vector<int>& cells,
                                                         int order = 2);

}  // namespace anomdiff::nlde
