// The self-similar mode (nlde/self_similar.hpp): the exact solution is stationary in
// xi = x/(D t)^beta, s = ln t, so a fixed grid follows it to t = 1e8 t0; the upwind drift flux
// creates no undershoots at a porous-medium front; mass is conserved; a Gaussian start
// relaxes to the exact profile.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "nlde/barenblatt.hpp"
#include "nlde/nlde_solve.hpp"
#include "nlde/self_similar.hpp"

namespace anomdiff::nlde {
namespace {

constexpr double kT0 = 1.0;
constexpr double kMassTolerance = 1e-12;  // the bound for zero-flux boundaries
constexpr double kAtol = 1e-14;           // SolverOptions' default absolute tolerance
// The semi-discrete scheme keeps P >= 0 exactly; the BDF steps may undershoot ahead of a
// porous-medium front by about the absolute tolerance (measured <= 10 atol).
constexpr double kUndershoot = 100 * kAtol;
// L1 of rounding in cell averages of unit mass: ~500 ulps of 1 (the exact averages come from
// differences of cdf values, each ~1e-16 relative, over up to 400 cells; measured 7e-15 to
// 1.2e-14 for the exact steady state of FrontAlignedFaces).
constexpr double kRoundingL1 = 500 * 2.2e-16;

NldeResult run(
    double nu, int cells, InitialKind initial, double half_width = 0.0, bool nonnegative = false) {
  NldeProblem p;
  p.nu = nu;
  p.D = 0.7;
  p.t0 = kT0;
  p.times = {1e2 * kT0, 1e4 * kT0, 1e8 * kT0};
  p.cells = cells;
  p.half_line = true;
  p.mode = SolveMode::kSelfSimilar;
  p.initial = initial;
  p.half_width = half_width;
  SolverOptions o;
  o.rtol = 1e-9;
  o.atol = kAtol;
  o.nonnegative = nonnegative;
  return solve(p, o);
}

class SelfSimilar : public ::testing::TestWithParam<double> {};

TEST_P(SelfSimilar, FollowsTheExactSolutionToOneHundredMillionT0) {
  const double nu = GetParam();
  std::vector<double> final_errors;
  for (int cells : {200, 400}) {
    const NldeResult r = run(nu, cells, InitialKind::kExact);
    ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
    ASSERT_EQ(r.outputs.size(), 3u);
    for (const NldeOutput& out : r.outputs) {
      EXPECT_GE(out.min_p_raw, -kUndershoot) << "undershoot at t = " << out.t;
      EXPECT_GE(out.min_p, 0.0);
      EXPECT_LT(std::abs(out.mass / r.mass_initial - 1), kMassTolerance) << "t = " << out.t;
    }
    final_errors.push_back(r.outputs.back().error_l1);
    std::printf(
        "self-similar nu = %.1f cells = %d: L1 error at t = 1e2, 1e4, 1e8: %.3e %.3e "
        "%.3e; steps %ld\n",
        nu, cells, r.outputs[0].error_l1, r.outputs[1].error_l1, r.outputs[2].error_l1,
        r.stats.steps);
    // Stationary: the error settles at the discrete steady state's distance to the exact one;
    // from 1e4 to 1e8 t0 it changes by less than 1% of itself, or by rounding where that
    // distance is itself rounding (nu = 2 on front-aligned faces, FrontAlignedFaces below).
    EXPECT_NEAR(r.outputs[2].error_l1, r.outputs[1].error_l1,
                1e-2 * r.outputs[1].error_l1 + kRoundingL1);
  }
  // Well balanced: the steady state is the exact profile at the centres, second order where
  // the profile is smooth (nu <= 1: ratio 4.0 measured; > 3.0 asserted, order > 1.58). For
  // nu > 1 the front cell dominates and the ratio wanders with the front's position in its
  // cell (docs/nlde.md); only the size is asserted there.
  if (nu <= 1.0) {
    EXPECT_GT(final_errors[0] / final_errors[1], 3.0);
  }
  EXPECT_LT(final_errors[1], 1e-3);  // measured 2.6e-4 (nu = 0.5) and below
}

TEST_P(SelfSimilar, GaussianStartRelaxesToTheExactProfile) {
  const double nu = GetParam();
  // One mesh for both runs (the Gaussian's default domain is the wider one).
  NldeProblem probe;
  probe.nu = nu;
  probe.D = 0.7;
  probe.times = {1e8 * kT0};
  probe.cells = 200;
  probe.half_line = true;
  probe.mode = SolveMode::kSelfSimilar;
  probe.initial = InitialKind::kGaussian;
  const double L = resolve_mesh(probe).half_width;
  const NldeResult gauss = run(nu, 200, InitialKind::kGaussian, L);
  const NldeResult exact = run(nu, 200, InitialKind::kExact, L);
  ASSERT_EQ(gauss.status, SolveStatus::kSuccess) << gauss.message;
  ASSERT_EQ(exact.status, SolveStatus::kSuccess) << exact.message;
  std::printf(
      "self-similar nu = %.1f Gaussian start: L1 distance to exact at 1e2, 1e4, 1e8: "
      "%.3e %.3e %.3e (exact start: %.3e)\n",
      nu, gauss.outputs[0].error_l1, gauss.outputs[1].error_l1, gauss.outputs[2].error_l1,
      exact.outputs[2].error_l1);
  // Relaxation: at 1e8 t0 the Gaussian start sits at the exact start's discrete steady state
  // (to 1% of its distance from the exact profile, or the rtol-level floor).
  EXPECT_NEAR(gauss.outputs[2].error_l1, exact.outputs[2].error_l1,
              1e-2 * exact.outputs[2].error_l1 + 1e-8);
  for (const NldeOutput& out : gauss.outputs) {
    EXPECT_GE(out.min_p_raw, -kUndershoot);
    EXPECT_GE(out.min_p, 0.0);
    // Mass of the reported (clamped, rescaled) profile; the clamped amount is bounded too.
    EXPECT_LT(out.undershoot_mass, 1e3 * kAtol);  // ~100 cells ahead of the front at <= 10 atol
    EXPECT_LT(std::abs(out.mass / gauss.mass_initial - 1), kMassTolerance);
  }
  // CVODE's inequality constraints shrink the BDF undershoots to far below atol (its test
  // tolerates tiny violations: measured -1e-62 and smaller), at a cost in mass conservation.
  const NldeResult constrained = run(nu, 200, InitialKind::kGaussian, L, true);
  ASSERT_EQ(constrained.status, SolveStatus::kSuccess) << constrained.message;
  for (const NldeOutput& out : constrained.outputs) EXPECT_GE(out.min_p_raw, -1e-6 * kAtol);
}

INSTANTIATE_TEST_SUITE_P(Regimes, SelfSimilar, ::testing::Values(0.5, 1.0, 2.0, 3.0));

// nu = 2: the exact profile is a parabola, P = (C - k xi^2)_+ with 2k = beta/2, and on a uniform
// mesh its exact cell averages C - k (c_i^2 + h^2/12) give mu_i = 2 P_i + beta c_i^2/2 = const
// on the positive cells. With a face on the front xi_f, the first empty cell has mu = beta c^2/2
// > 2C, so the upwinded mobility there is its own P = 0 and no flux leaves: the exact cell
// averages are a discrete steady state, and the error is rounding. Without the face on the front
// the front cell is partly full and carries an O(h^2) error.
TEST(SelfSimilar, FrontAlignedFacesMakeThePorousMediumSteadyStateExact) {
  for (int cells : {50, 101}) {
    for (bool half_line : {true, false}) {
      NldeProblem p;
      p.nu = 2.0;
      p.times = {1e3};
      p.cells = cells;
      p.half_line = half_line;
      p.mode = SolveMode::kSelfSimilar;
      SolverOptions o;
      o.rtol = 1e-9;  // as above: the steady state to rounding (rtol 1e-6 leaves ~5e-13)
      const NldeResult aligned = solve(p, o);
      p.align_front = false;
      const NldeResult plain = solve(p, o);
      ASSERT_EQ(aligned.status, SolveStatus::kSuccess) << aligned.message;
      ASSERT_EQ(plain.status, SolveStatus::kSuccess) << plain.message;
      const double xi_f = front(Barenblatt(2.0), 1.0);
      std::printf(
          "nu = 2, %d cells%s: L1 aligned %.3e (L = %.6g, front at %.6g), plain %.3e "
          "(L = %.6g)\n",
          cells, half_line ? " (half line)" : "", aligned.outputs.back().error_l1,
          aligned.mesh.half_width, xi_f, plain.outputs.back().error_l1, plain.mesh.half_width);
      EXPECT_LT(aligned.outputs.back().error_l1, kRoundingL1);
      EXPECT_GT(plain.outputs.back().error_l1, 1e3 * kRoundingL1);
      // The aligned half width moved by less than a cell from front_margin * xi_f.
      const double h = (half_line ? 1.0 : 2.0) * plain.mesh.half_width / cells;
      EXPECT_LT(std::abs(aligned.mesh.half_width - plain.mesh.half_width), h);
    }
  }
}

TEST(SelfSimilar, EquationHasUnitDiffusivityAndDriftBeta) {
  const MolEquation e = self_similar_equation(3.0);
  EXPECT_EQ(e.D, 1.0);
  EXPECT_EQ(e.drift, 0.25);
  EXPECT_DOUBLE_EQ(similarity_length(3.0, 2.0, 8.0), 2.0);  // (2*8)^(1/4)
}

}  // namespace
}  // namespace anomdiff::nlde
