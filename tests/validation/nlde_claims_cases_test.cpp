#include "validation/cases/nlde_claims_cases.hpp"

#include <gtest/gtest.h>

namespace anomdiff::validation {
namespace {

TEST(NldeClaims, MsdScalingIsMeasuredAndHolds) {
  // The nlde suite measures |gamma - 2/(3-q)| <= 5e-4 with this configuration; the claim's
  // verdict uses the 1e-3 bound, so "holds" is the expected outcome of a correct solver.
  const Claim claim = claim_msd_scaling(false);
  EXPECT_EQ(claim.id, 1);
  EXPECT_EQ(claim.verdict, Verdict::kHolds) << claim.result;
  EXPECT_NE(claim.result.find("q = 1.5"), std::string::npos);
}

TEST(NldeClaims, GammaTableHasOneHoldingCheckPerQAndAFailedSolveFails) {
  GammaTable table = nlde_gamma_table(false);
  ASSERT_EQ(table.rows.size(), 6u);
  for (const Check& c : nlde_gamma_checks(table)) {
    EXPECT_EQ(c.verdict, Verdict::kHolds) << c.name << ": " << c.measured;
  }
  // The verdicts are computed from the rows: a wrong exponent or a failed solve fails.
  table.rows[2].gamma_measured += 2e-3;
  table.rows[4].solved = false;
  const std::vector<Check> checks = nlde_gamma_checks(table);
  EXPECT_EQ(checks[2].verdict, Verdict::kFails);
  EXPECT_EQ(checks[4].verdict, Verdict::kFails);
  EXPECT_EQ(claim_msd_scaling(table).verdict, Verdict::kInconclusive);
}

TEST(NldeClaims, GaussianStartTendsToTheQGaussianNotTheGaussian) {
  // The NLDE's attractor is its self-similar source solution (docs/nlde.md): from a Gaussian
  // start the unit-variance profile approaches the q-Gaussian, so the paper's claim 5 fails.
  const Claim claim = claim_tends_to_gaussian(false);
  EXPECT_EQ(claim.id, 5);
  EXPECT_EQ(claim.verdict, Verdict::kFails) << claim.result;
}

}  // namespace
}  // namespace anomdiff::validation
