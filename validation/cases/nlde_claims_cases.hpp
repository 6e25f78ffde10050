// The seed paper's claims about the NLDE itself, decided by our solver (nlde/nlde_solve.hpp):
// claim 1 (<x^2> ~ t^(2/(3-q))) and claim 5 (solutions tend to a Gaussian for q < 5/3).
#pragma once

#include <string>
#include <vector>

#include "validation/check.hpp"
#include "validation/claim.hpp"

namespace anomdiff::validation {

// The gamma(q) table: gamma measured from the numerical <x^2>(t) of the exact-start problem,
// against 2/(3-q), for q in {-1, 0, 0.5, 1, 1.2, 1.5} (t from 1 to 100 quick, 1 to 1e4 full).
struct GammaRow {
  double q = 1.0;
  bool solved = false;
  std::string message;  // the solver's, when it failed
  double gamma_measured = 0.0;
  double gamma_exact = 1.0;
};
struct GammaTable {
  double t_last = 1e2;
  std::vector<GammaRow> rows;
};
[[nodiscard]] GammaTable nlde_gamma_table(bool full);
// One verification check per row (|gamma - 2/(3-q)| <= 1e-3).
[[nodiscard]] std::vector<Check> nlde_gamma_checks(const GammaTable& table);

// Claim 1, decided by the table.
[[nodiscard]] Claim claim_msd_scaling(const GammaTable& table);
[[nodiscard]] Claim claim_msd_scaling(bool full);

// Claim 5: started from a Gaussian, the unit-variance numerical profile at late times is
// compared in L1 with the unit-variance Gaussian and with the unit-variance q-Gaussian of the
// same q, for q in {0.5, 1.5}.
[[nodiscard]] Claim claim_tends_to_gaussian(bool full);

}  // namespace anomdiff::validation
