// The MSD exponent gamma measured from <x^2>(t) of the numerical solution against 2/(3 - q)
// (issue requirement: <= 1e-3 for q in {-1, 0, 0.5, 1, 1.2, 1.5, 1.6}), and the truncated-
// domain bias of fast diffusion: measured with a domain chosen from the tail mass only, and
// removed by the domain chosen from the exact second moment (NldeProblem::moment_bias).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "nlde/barenblatt.hpp"
#include "nlde/nlde_solve.hpp"

namespace anomdiff::nlde {
namespace {

constexpr double kT0 = 1.0;
constexpr double kT = 100.0;  // two decades: a relative error e in <x^2> moves gamma by e/4.6
constexpr int kCells = 400;   // half line, sinh mesh

NldeResult run(double q, double moment_bias) {
  NldeProblem p;
  p.nu = 2.0 - q;
  p.t0 = kT0;
  p.times = {kT};
  p.cells = kCells;
  p.half_line = true;
  p.mesh = MeshKind::kSinh;  // resolves sigma(t0) and sigma(T) = 100^beta sigma(t0) alike
  p.moment_bias = moment_bias;
  p.mode = SolveMode::kPhysical;  // gamma from <x^2>(t) of a moving profile, not by construction
  SolverOptions o;
  o.rtol = 1e-10;  // time error ~1e-10, negligible against the ~1e-5 spatial error in <x^2>
  return solve(p, o);
}

class GammaExponent : public ::testing::TestWithParam<double> {};

TEST_P(GammaExponent, MeasuredFromTheSecondMomentMatchesTwoOverThreeMinusQ) {
  constexpr double kGammaTolerance = 1e-3;  // the issue's bound; measured <= 5e-4 (report)
  const double q = GetParam();
  const NldeResult r = run(q, 1e-6);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  std::printf("q = %4.1f  gamma measured = %.7f  exact = %.7f  diff = %+.2e  (L = %.3g)\n", q,
              r.gamma_measured, r.gamma_exact, r.gamma_measured - r.gamma_exact, r.mesh.half_width);
  EXPECT_NEAR(r.gamma_measured, 2.0 / (3.0 - q), kGammaTolerance);
}

INSTANTIATE_TEST_SUITE_P(IssueQs,
                         GammaExponent,
                         ::testing::Values(-1.0, 0.0, 0.5, 1.0, 1.2, 1.5, 1.6));

// For q = 1.6 the x^2-weighted tail decays as L^(-1/3): a domain that leaves out only 1e-9 of
// the mass biases <x^2> by percents and gamma by ~1e-2; the exact solution predicts that bias.
TEST(GammaExponent, TruncationBiasOfFastDiffusionIsPredictedAndRemoved) {
  const double q = 1.6;
  const NldeResult tail_only = run(q, 0.0);
  const NldeResult controlled = run(q, 1e-6);
  ASSERT_EQ(tail_only.status, SolveStatus::kSuccess) << tail_only.message;
  const Barenblatt b(2.0 - q);
  const double L = tail_only.mesh.half_width;
  const double bias0 = 1 - truncated_second_moment(b, L, kT0) / second_moment(b, kT0);
  const double bias1 = 1 - truncated_second_moment(b, L, kT) / second_moment(b, kT);
  // gamma on [-L, L] if <x^2> were the exact truncated one: the predicted slope error.
  const double predicted = std::log((1 - bias1) / (1 - bias0)) / std::log(kT / kT0);
  const double observed = tail_only.gamma_measured - tail_only.gamma_exact;
  std::printf(
      "q = 1.6, tail-mass domain L = %.3g: <x^2> bias %.2e (t0) %.2e (T); gamma error "
      "%+.2e (predicted from the exact truncated moment %+.2e); moment-bias domain "
      "L = %.3g: %+.2e\n",
      L, bias0, bias1, observed, predicted, controlled.mesh.half_width,
      controlled.gamma_measured - controlled.gamma_exact);
  EXPECT_GT(std::abs(observed), 1e-3);  // the bias is real at this domain ...
  // ... and of the size the exact truncated moment predicts (the reflected tail mass and the
  // discretisation error account for the rest: within a factor 2).
  EXPECT_GT(observed / predicted, 0.5);
  EXPECT_LT(observed / predicted, 2.0);
  EXPECT_LT(std::abs(controlled.gamma_measured - controlled.gamma_exact), 1e-3);
}

}  // namespace
}  // namespace anomdiff::nlde
