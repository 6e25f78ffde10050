// Verification of the q-Gaussian family for the report, and the paper's claims that rest on
// it alone (claims 2 and 3 of the validation issue).
#pragma once

#include <vector>

#include "validation/check.hpp"
#include "validation/claim.hpp"

namespace anomdiff::validation {

// pdf, cdf and quantile against Boost.Math's students_t / beta / normal distributions over
// q in [-3, 2.95]; normalisation against GSL quadrature.
[[nodiscard]] std::vector<Check> qgaussian_verification();

// Claim 2: "gamma = 4/3 gives q = 3/2" (seed paper, Sec. 4, from <x^2> ~ t^(2/(3-q))).
[[nodiscard]] Claim claim_gamma_four_thirds_gives_q_three_halves();

// Claim 3: the unit-variance q = 3/2 solution is (2/pi)/(1 + x^2)^2 (seed paper, Eq. 14).
[[nodiscard]] Claim claim_unit_variance_profile();

}  // namespace anomdiff::validation
