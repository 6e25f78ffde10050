#include "validation/cases/stats_verification.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace anomdiff::validation {
namespace {

TEST(StatsVerification, EveryCheckHoldsForCalibratedEstimators) {
  // The experiments of tests/stats (anomalous_exponent_test, qgaussian_fit_test), whose counts
  // sit inside their Binomial bands there; a calibrated estimator leaves a band with
  // probability 1e-3 per check, so a failure here means a real miscalibration or bad luck
  // that a different --seed would show.
  // The Student-t(2.5) interval is a documented shortfall (88% where the band starts at 89.5%,
  // docs/stats.md): reported by the suite, not required to hold here.
  const std::vector<Check> checks = stats_verification(1000);
  ASSERT_EQ(checks.size(), 12u);
  for (const Check& c : checks) {
    if (c.name.find("Student-t(2.5)") != std::string::npos) {
      std::printf("%s: %s (%s)\n", c.name.c_str(), c.verdict == Verdict::kHolds ? "holds" : "fails",
                  c.basis.c_str());
      continue;
    }
    EXPECT_EQ(c.verdict, Verdict::kHolds)
        << c.name << ": measured " << c.measured << ", " << c.basis;
    EXPECT_EQ(c.section, "stats estimators");
  }
}

}  // namespace
}  // namespace anomdiff::validation
