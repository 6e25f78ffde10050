// The accuracy controller of solve() (SolverOptions::accuracy, nlde/nlde_solve.hpp): asked for
// an L1 error EPS at the last time, it returns a profile whose error against the exact solution
// is <= EPS, with an a-posteriori estimate of that error, for fast diffusion (order 4), the
// porous medium with a front (order 2, front-aligned), and general data in physical mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "nlde/nlde_solve.hpp"

namespace anomdiff::nlde {
namespace {

// The estimate's factor: it assumes the asymptotic rate of the last two levels (16 for
// order 4, 2^p with p observed for the front), which the measured errors follow to 30%
// (estimate/achieved 0.72-1.1 over EPS = 1e-4 ... 1e-8, nu = 0.5 and 3); a factor 3 each way.
constexpr double kEstimateFactor = 3.0;

NldeResult run(double nu, double eps, InitialKind initial = InitialKind::kExact) {
  NldeProblem p;
  p.nu = nu;
  p.times = {1000.0};
  p.half_line = true;
  p.initial = initial;
  SolverOptions o;
  o.accuracy = eps;
  return solve(p, o);
}

std::string meshes(const NldeResult& r) {
  std::string s;
  for (int n : r.mesh_cells) s += std::to_string(n) + " ";
  return s;
}

struct AccuracyCase {
  double nu;
  double eps;
};

class Accuracy : public ::testing::TestWithParam<AccuracyCase> {};

TEST_P(Accuracy, ReachesTheRequestedL1AndEstimatesIt) {
  const AccuracyCase c = GetParam();
  const NldeResult r = run(c.nu, c.eps);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  const double achieved = r.outputs.back().error_l1;
  std::printf(
      "nu = %.1f accuracy %.1e: achieved %.3e, estimate %.3e, order %d on %d cells, meshes "
      "%s, %ld steps\n",
      c.nu, c.eps, achieved, r.error_estimate, r.order, r.mesh.cells, meshes(r).c_str(),
      r.stats.steps);
  EXPECT_TRUE(r.self_similar);
  EXPECT_TRUE(r.exact_known);
  EXPECT_EQ(r.order, c.nu <= 1.0 ? 4 : 2);
  EXPECT_LE(achieved, c.eps);
  EXPECT_LE(r.error_estimate, c.eps);
  // Where the error is far below EPS its estimate's relative accuracy does not matter (nu = 2:
  // the exact steady state, left only by the time integration's transient, ~1e-13).
  if (achieved > 1e-3 * c.eps) {
    EXPECT_LT(r.error_estimate, kEstimateFactor * achieved);
    EXPECT_GT(r.error_estimate, achieved / kEstimateFactor);
  }
  EXPECT_LT(std::abs(r.outputs.back().mass / r.mass_initial - 1.0), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Regimes,
                         Accuracy,
                         ::testing::Values(AccuracyCase{0.5, 1e-5},
                                           AccuracyCase{0.5, 1e-7},
                                           AccuracyCase{1.0, 1e-6},
                                           AccuracyCase{2.0, 1e-6},
                                           AccuracyCase{3.0, 1e-4}));

// A Gaussian start is solved in physical mode (no stationary profile); the controller then
// rests on its estimate alone (the exact solution of this start is not known).
TEST(Accuracy, GaussianStartInPhysicalModeReportsItsEstimate) {
  const NldeResult r = run(0.5, 1e-5, InitialKind::kGaussian);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  EXPECT_FALSE(r.self_similar);
  EXPECT_FALSE(r.exact_known);
  EXPECT_LE(r.error_estimate, 1e-5);
  std::printf("Gaussian start nu = 0.5: estimate %.3e on %d cells (meshes %s)\n", r.error_estimate,
              r.mesh.cells, meshes(r).c_str());
}

// Physical mode with a moving front (nu = 2, 3): no extrapolation (the front's error oscillates
// with its position in its cell), the finest mesh, the estimate from the front's rate.
TEST(Accuracy, PhysicalModeWithAMovingFront) {
  for (double nu : {2.0, 3.0}) {
    NldeProblem p;
    p.nu = nu;
    p.times = {10.0};
    p.half_line = true;
    p.mode = SolveMode::kPhysical;
    SolverOptions o;
    o.accuracy = 1e-4;
    const NldeResult r = solve(p, o);
    ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
    const double achieved = r.outputs.back().error_l1;
    std::printf("physical nu = %.0f accuracy 1e-4: achieved %.3e, estimate %.3e on %d cells\n", nu,
                achieved, r.error_estimate, r.mesh.cells);
    EXPECT_FALSE(r.self_similar);
    EXPECT_TRUE(r.extrapolation_powers.empty());
    EXPECT_LE(achieved, 1e-4);
    EXPECT_LT(r.error_estimate, kEstimateFactor * achieved);
    EXPECT_GT(r.error_estimate, achieved / kEstimateFactor);
  }
}

TEST(Accuracy, MaxCellsBoundsTheSequenceAndSaysSo) {
  NldeProblem p;
  p.nu = 3.0;
  p.times = {1000.0};
  p.half_line = true;
  SolverOptions o;
  o.accuracy = 1e-9;  // order 1.5 would need ~1e6 cells
  o.max_cells = 256;
  const NldeResult r = solve(p, o);
  EXPECT_EQ(r.status, SolveStatus::kFailure);
  EXPECT_NE(r.message.find("not reached"), std::string::npos) << r.message;
  EXPECT_GT(r.error_estimate, 1e-9);
  EXPECT_FALSE(r.outputs.empty());
}

}  // namespace
}  // namespace anomdiff::nlde
