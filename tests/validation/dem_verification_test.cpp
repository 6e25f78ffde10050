#include "validation/cases/dem_verification.hpp"

#include <gtest/gtest.h>

namespace anomdiff::validation {
namespace {

TEST(DemVerification, EveryCheckHoldsForTheSimulator) {
  // The configurations of tests/dem/collision_test.cpp and neighbor_list_test.cpp, where the
  // same bounds are asserted case by case.
  const std::vector<Check> checks = dem_verification();
  ASSERT_EQ(checks.size(), 9u);
  for (const Check& c : checks) {
    EXPECT_EQ(c.verdict, Verdict::kHolds) << c.name << ": measured " << c.measured;
    EXPECT_EQ(c.section, "DEM");
  }
}

}  // namespace
}  // namespace anomdiff::validation
