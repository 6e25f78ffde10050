// Verification of the NLDE solver for the report: observed L1 order of accuracy against the
// exact cell averages and against a manufactured solution, mass conservation with zero-flux
// boundaries, and positivity. (The gamma(q) table: validation/cases/nlde_claims_cases.hpp.)
#pragma once

#include <vector>

#include "validation/check.hpp"

namespace anomdiff::validation {

// nu in {0.5, 1} (order 2 +- 0.1 on half-line meshes of 50..400 cells, t0 = 1 -> 10), the
// manufactured solution for nu in {0.5, 1, 2, 3} (order 2 +- 0.1, 25..200 cells), and
// nu in {0.5, 1, 2} (mass and positivity at 400 cells).
[[nodiscard]] std::vector<Check> nlde_verification();

}  // namespace anomdiff::validation
