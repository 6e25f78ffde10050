#include "validation/cases/qgaussian_cases.hpp"

#include <gtest/gtest.h>

namespace anomdiff::validation {
namespace {

TEST(QGaussianCases, EveryVerificationCheckHolds) {
  const std::vector<Check> checks = qgaussian_verification();
  ASSERT_EQ(checks.size(), 4u);
  for (const Check& c : checks) {
    EXPECT_EQ(c.verdict, Verdict::kHolds) << c.name << ": " << c.measured << " > " << c.tolerance;
    EXPECT_GT(c.digits, 11.0) << c.name;
  }
}

TEST(QGaussianCases, ClaimsTwoAndThreeAreComputedAndHold) {
  const Claim two = claim_gamma_four_thirds_gives_q_three_halves();
  EXPECT_EQ(two.id, 2);
  EXPECT_EQ(two.verdict, Verdict::kHolds) << two.result;
  const Claim three = claim_unit_variance_profile();
  EXPECT_EQ(three.id, 3);
  EXPECT_EQ(three.verdict, Verdict::kHolds) << three.result;
  EXPECT_NE(three.result.find("variance"), std::string::npos);
}

}  // namespace
}  // namespace anomdiff::validation
