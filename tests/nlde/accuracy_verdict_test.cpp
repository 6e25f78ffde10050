// accuracy_shortfall() (nlde/accuracy_verdict.hpp, issue 14 item 5): the runs that finished
// with status success and L1 errors of 0.1-1.8 are refused with their reason, the accurate
// runs at the same extreme scales (self-similar mode) and the ordinary ones are not.
#include "nlde/accuracy_verdict.hpp"

#include <gtest/gtest.h>

#include <string>

#include "nlde/nlde_solve.hpp"

namespace anomdiff::nlde {
namespace {

NldeResult run_on_40_cells(double nu, double D, double t, SolveMode mode) {
  NldeProblem p;
  p.nu = nu;
  p.D = D;
  p.times = {t};
  p.cells = 40;
  p.mode = mode;
  return solve(p);
}

TEST(AccuracyShortfall, PhysicalModeAtTOf1e300IsUncontrolledByAtol) {
  // The solution's values (~1e-100 over a domain of ~1e100) lie far below atol = 1e-14.
  const NldeResult r = run_on_40_cells(2.0, 1.0, 1e300, SolveMode::kPhysical);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  EXPECT_GT(r.outputs.back().error_l1, 1.0);  // the defect: a wrong profile marked success
  const std::string why = accuracy_shortfall(r);
  EXPECT_NE(why.find("time integration does not control"), std::string::npos) << why;
}

TEST(AccuracyShortfall, PhysicalModeAtDOf1e300IsUncontrolledByAtol) {
  const NldeResult r = run_on_40_cells(2.0, 1e300, 10.0, SolveMode::kPhysical);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  EXPECT_NE(accuracy_shortfall(r).find("absolute tolerance"), std::string::npos);
}

TEST(AccuracyShortfall, NearCauchyTailsOn40CellsAreNotResolved) {
  const NldeResult r = run_on_40_cells(1e-6, 1.0, 10.0, SolveMode::kAutomatic);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  ASSERT_GT(r.outputs.back().error_l1, kOneDigitFraction * r.mass_initial);
  const std::string why = accuracy_shortfall(r);
  EXPECT_NE(why.find("does not resolve"), std::string::npos) << why;
  EXPECT_NE(why.find("40 cells"), std::string::npos) << why;
}

TEST(AccuracyShortfall, SelfSimilarModeAtExtremeScalesIsTrusted) {
  // In self-similar variables t = 1e300 or D = 1e300 is only a rescaling: accurate, accepted.
  for (const auto& [D, t] : {std::pair{1.0, 1e300}, std::pair{1e300, 10.0}}) {
    const NldeResult r = run_on_40_cells(2.0, D, t, SolveMode::kAutomatic);
    ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
    EXPECT_LT(r.outputs.back().error_l1, 1e-10);
    EXPECT_EQ(accuracy_shortfall(r), "") << "D = " << D << ", t = " << t;
  }
}

TEST(AccuracyShortfall, OrdinaryCoarseRunsAreTrusted) {
  // 40 cells at nu = 0.5 and 3 in both modes: L1 errors of 1e-3 .. 3e-2, a coarse but
  // correct answer.
  for (double nu : {0.5, 3.0}) {
    for (SolveMode mode : {SolveMode::kAutomatic, SolveMode::kPhysical}) {
      const NldeResult r = run_on_40_cells(nu, 1.0, 10.0, mode);
      ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
      EXPECT_EQ(accuracy_shortfall(r), "") << "nu = " << nu;
    }
  }
}

TEST(AccuracyShortfall, AnAchievedErrorBeyondTheEstimatesFactorIsRefused) {
  NldeProblem p;
  p.nu = 0.5;
  SolverOptions o;
  o.accuracy = 1e-5;
  NldeResult r = solve(p, o);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  EXPECT_EQ(accuracy_shortfall(r), "");
  // The same result had its estimate been wrong by more than the documented factor.
  r.outputs.back().error_l1 = 1.01 * kEstimateFactor * r.accuracy;
  EXPECT_NE(accuracy_shortfall(r).find("error estimate failed"), std::string::npos);
}

TEST(AccuracyShortfall, AFailedSolveKeepsItsMessage) {
  NldeResult r;
  r.status = SolveStatus::kFailure;
  r.message = "CVODE: too much work";
  EXPECT_EQ(accuracy_shortfall(r), "CVODE: too much work");
}

}  // namespace
}  // namespace anomdiff::nlde
