// Whether a successful solve() may be reported as an answer (issue 14, item 5): CVODE can
// finish without complaint on a problem whose numbers have left the scales the mesh and the
// tolerances were made for (t or D of 1e300 in physical mode, nu = 1e-6 on 40 cells), so
// "status success" alone would vouch for an L1 error of 1.8. accuracy_shortfall() checks, in
// this order, and returns the first reason found (empty: trusted):
//
//  1. The time integration is controlled. CVODE's error test bounds each cell's local error by
//     about atol where atol dominates rtol |p| (small p), so one step may move an L1 of
//     atol x (domain length) in the solver's variables. Where that footprint exceeds a tenth of
//     the mass the error test does not constrain the answer at the one-digit level.
//  2. With exact initial data (exact_known) the achieved L1 error to the exact solution is
//     known: above a tenth of the mass (a total-variation distance over 5%: not one correct
//     digit in any probability the profile gives) the mesh does not resolve the solution.
//  3. Under the accuracy controller (accuracy > 0) with exact_known, the achieved error may
//     exceed EPS by at most the estimate's documented factor 3 (tests/nlde/accuracy_test.cpp:
//     estimate/achieved measured 0.72-1.1); beyond it the estimate failed.
// (The controller's estimate above EPS is already a failure status of solve(); a step size
// that collapses is CVODE's failure, status failure too.)
#pragma once

#include <string>

#include "nlde/nlde_solve.hpp"

namespace anomdiff::nlde {

// A tenth of the mass: the one-correct-digit line of checks 1 and 2.
inline constexpr double kOneDigitFraction = 0.1;
// The factor the controller's estimate is documented to hold (check 3).
inline constexpr double kEstimateFactor = 3.0;

// The reason `result` (status success) cannot be trusted, or "" when it can. A result whose
// status is not success is returned with its own message.
[[nodiscard]] std::string accuracy_shortfall(const NldeResult& result);

}  // namespace anomdiff::nlde
