// Shapes of the normalised numerical solution: at q = 3/2 the unit-variance profile is
// (2/pi)/(1 + x^2)^2 (seed paper, Eq. 14), and a Gaussian start approaches the q-Gaussian of
// q = 2 - nu at late times, not a Gaussian (recorded in docs/nlde.md; the validation issue
// turns this into a verdict on the seed's claim that the solutions "tend to a Gaussian").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "nlde/nlde_solve.hpp"
#include "nlde/qgaussian.hpp"

namespace anomdiff::nlde {
namespace {

// L1 distance between the numerical output rescaled to unit mass and unit variance (its own
// measured ones) and the cell averages of a reference distribution, from its cdf.
double unit_variance_l1(const NldeOutput& out, const std::function<double(double)>& cdf) {
  const double sd = std::sqrt(out.second_moment / out.mass);
  double l1 = 0.0;
  for (std::size_t i = 0; i < out.x.size(); ++i) {
    const double lo = (out.x[i] - 0.5 * out.width[i]) / sd;
    const double hi = (out.x[i] + 0.5 * out.width[i]) / sd;
    const double reference_mass = cdf(hi) - cdf(lo);
    l1 += std::abs(out.width[i] * out.p[i] / out.mass - reference_mass);
  }
  return 2.0 * l1;  // half-line runs below
}

// Antiderivative of (2/pi)/(1 + x^2)^2: (atan x + x/(1 + x^2))/pi + 1/2.
double seed_eq14_cdf(double x) { return (std::atan(x) + x / (1 + x * x)) / M_PI + 0.5; }
double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(Shape, UnitVarianceProfileAtQThreeHalvesIsSeedEquation14) {
  std::vector<double> distances;
  for (int cells : {200, 400}) {
    NldeProblem p;
    p.nu = 0.5;
    p.times = {10.0};
    p.cells = cells;
    p.half_line = true;
    p.mode = SolveMode::kPhysical;
    p.moment_bias = 1e-6;  // the unit-variance scaling needs <x^2>: the domain for it
    SolverOptions o;
    o.rtol = 1e-10;
    const NldeResult r = solve(p, o);
    ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
    distances.push_back(unit_variance_l1(r.outputs.back(), seed_eq14_cdf));
  }
  const double gaussian = [] {
    NldeProblem p;
    p.nu = 0.5;
    p.times = {10.0};
    p.half_line = true;
    return unit_variance_l1(solve(p).outputs.back(), standard_normal_cdf);
  }();
  std::printf(
      "q = 3/2 unit-variance L1 distance to (2/pi)/(1+x^2)^2: %.3e (200 cells), %.3e "
      "(400); to the unit Gaussian: %.3f\n",
      distances[0], distances[1], gaussian);
  // Second order measured in nlde_convergence_test: halving h divides the error by ~4; >= 3
  // leaves room for the variance estimate's own O(h^2) error.
  EXPECT_GT(distances[0] / distances[1], 3.0);
  EXPECT_LT(distances[1], 1e-3);  // the 400-cell error measured 2.6e-4 in L1 vs exact
  EXPECT_GT(gaussian, 0.05);      // and clearly not a Gaussian
}

class LateTimeShape : public ::testing::TestWithParam<double> {};

TEST_P(LateTimeShape, GaussianStartApproachesTheQGaussianOfQTwoMinusNu) {
  const double nu = GetParam();
  const double q = 2.0 - nu;
  NldeProblem p;
  p.nu = nu;
  p.t0 = 1.0;
  p.times = {10.0, 100.0, 1e3, 1e4};
  p.initial = InitialKind::kGaussian;  // variance = the exact solution's at t0
  p.cells = 400;
  p.half_line = true;
  p.mesh = MeshKind::kSinh;
  SolverOptions o;
  o.rtol = 1e-9;
  const NldeResult r = solve(p, o);
  ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
  const QGaussian target = unit_variance_qgaussian(q);
  std::vector<double> to_q, to_gauss;
  for (const NldeOutput& out : r.outputs) {
    to_q.push_back(unit_variance_l1(out, [&](double x) { return cdf(target, x); }));
    to_gauss.push_back(unit_variance_l1(out, standard_normal_cdf));
    std::printf(
        "nu = %.1f t = %7.0f  L1 to unit-variance q-Gaussian (q = %.1f) %.3e, to Gaussian "
        "%.3e\n",
        nu, out.t, q, to_q.back(), to_gauss.back());
  }
  // The floor: the same distance for the exact start on the same mesh at the last time, i.e.
  // the discretisation error of this metric. The Gaussian start reaches it within a decade or
  // two and then stays there (the distances above stop falling at ~5e-4 / ~5e-5).
  NldeProblem exact_start = p;
  exact_start.initial = InitialKind::kExact;
  exact_start.mode = SolveMode::kPhysical;  // the same mesh and variables as the Gaussian start
  const NldeResult reference = solve(exact_start, o);
  ASSERT_EQ(reference.status, SolveStatus::kSuccess) << reference.message;
  const double floor =
      unit_variance_l1(reference.outputs.back(), [&](double x) { return cdf(target, x); });
  std::printf(
      "nu = %.1f exact start at t = 1e4: L1 to the q-Gaussian %.3e (discretisation floor)\n", nu,
      floor);
  EXPECT_LT(to_q.back(), to_q.front());
  EXPECT_LT(to_q.back(), 3.0 * floor);  // converged to the q-Gaussian within the mesh's error
  EXPECT_GT(to_gauss.back(), 100.0 * to_q.back());  // and far from a Gaussian
}

INSTANTIATE_TEST_SUITE_P(FastAndPorous, LateTimeShape, ::testing::Values(0.5, 2.0));

}  // namespace
}  // namespace anomdiff::nlde
