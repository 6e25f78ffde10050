#include "validation/cases/nlde_verification.hpp"

#include <gtest/gtest.h>

namespace anomdiff::validation {
namespace {

TEST(NldeVerification, EveryCheckHoldsForTheSolver) {
  // The same configurations as tests/nlde/nlde_convergence_test.cpp (orders 1.997..2.005
  // measured there, exact and manufactured) and mol_solver_test.cpp (mass drift <= 4e-15): a
  // correct solver holds all.
  const std::vector<Check> checks = nlde_verification();
  ASSERT_EQ(checks.size(), 12u);
  for (const Check& c : checks) {
    EXPECT_EQ(c.verdict, Verdict::kHolds) << c.name << ": measured " << c.measured;
  }
}

}  // namespace
}  // namespace anomdiff::validation
