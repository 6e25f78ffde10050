#include "validation/cases/stats_verification.hpp"

#include <gtest/gtest.h>

namespace anomdiff::validation {
namespace {

TEST(StatsVerification, EveryCheckHoldsForCalibratedEstimators) {
  // The experiments of tests/stats (anomalous_exponent_test, qgaussian_fit_test), whose counts
  // sit inside their Binomial bands there; a calibrated estimator leaves a band with
  // probability 1e-3 per check, so a failure here means a real miscalibration or bad luck
  // that a different --seed would show.
  const std::vector<Check> checks = stats_verification(1000);
  ASSERT_EQ(checks.size(), 9u);
  for (const Check& c : checks) {
    EXPECT_EQ(c.verdict, Verdict::kHolds)
        << c.name << ": measured " << c.measured << ", " << c.basis;
    EXPECT_EQ(c.section, "stats estimators");
  }
}

}  // namespace
}  // namespace anomdiff::validation
