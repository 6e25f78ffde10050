// The seed paper's claims about the NLDE itself, decided by our solver (nlde/nlde_solve.hpp):
// claim 1 (<x^2> ~ t^(2/(3-q))) and claim 5 (solutions tend to a Gaussian for q < 5/3).
#pragma once

#include "validation/claim.hpp"

namespace anomdiff::validation {

// Claim 1: gamma measured from the numerical <x^2>(t) of the exact-start problem, against
// 2/(3-q), for q in {-1, 0, 0.5, 1, 1.2, 1.5} (t from 1 to 100 quick, 1 to 1e4 full).
[[nodiscard]] Claim claim_msd_scaling(bool full);

// Claim 5: started from a Gaussian, the unit-variance numerical profile at late times is
// compared in L1 with the unit-variance Gaussian and with the unit-variance q-Gaussian of the
// same q, for q in {0.5, 1.5}.
[[nodiscard]] Claim claim_tends_to_gaussian(bool full);

}  // namespace anomdiff::validation
