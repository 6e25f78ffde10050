#include "validation/cases/nlde_printed_solution_case.hpp"

#include <gtest/gtest.h>

namespace anomdiff::validation {
namespace {

TEST(PrintedSolutionCase, IsDecidedByTheResidualAndFails) {
  // docs/nlde_exact_solution.md derives D_eff/D != 1 at every tested q, so the residual of the
  // printed form is O(0.1-1) while the control (the exact solution) stays at the difference
  // error: the case must conclude "fails", and say so with its figures.
  const Claim claim = claim_printed_solution_solves_nlde();
  EXPECT_EQ(claim.id, 4);
  EXPECT_EQ(claim.verdict, Verdict::kFails) << claim.result;
  EXPECT_NE(claim.result.find("q = 1.5"), std::string::npos);
}

}  // namespace
}  // namespace anomdiff::validation
