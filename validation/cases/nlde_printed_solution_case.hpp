// Claim 4: the seed paper's printed solution of the NLDE (its Eq. nlde2, with A_q and the
// factors (3 - q)) solves dp/dt = D d^2(p^nu)/dx^2 as written.
#pragma once

#include "validation/claim.hpp"

namespace anomdiff::validation {

// The PDE residual of the printed form with the normalising A_q = 1/C_q, by central
// differences, at q in {-1, 0, 0.5, 1, 1.2, 1.5}, against the same residual of the exact
// solution (nlde::Barenblatt) as the control that fixes the difference-error floor.
[[nodiscard]] Claim claim_printed_solution_solves_nlde();

}  // namespace anomdiff::validation
