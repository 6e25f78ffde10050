// LABELS long. Observed L1 order against the exact Barenblatt-Pattle cell averages for the
// porous-medium exponents nu = 2, 3, where the solution is not smooth at the front
// p ~ (x_f - x)^(1/(nu-1)): the order is measured and reported, and asserted only to lie
// between the front-limited bound and 2 (docs/nlde.md, "Order of accuracy").
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "nlde/nlde_solve.hpp"
#include "nlde/observed_order.hpp"

namespace anomdiff::nlde {
namespace {

class PorousOrder : public ::testing::TestWithParam<double> {};

TEST_P(PorousOrder, MeasuredOrderLiesBetweenTheFrontBoundAndTwo) {
  const double nu = GetParam();
  const std::vector<int> meshes = {100, 200, 400, 800, 1600};
  std::vector<double> errors;
  for (int n : meshes) {
    NldeProblem p;
    p.nu = nu;
    p.times = {10.0};
    p.cells = n;
    p.half_line = true;
    p.mode = SolveMode::kPhysical;  // the moving front (self-similar, aligned: docs/nlde.md)
    SolverOptions o;
    o.rtol = 1e-10;
    const NldeResult r = solve(p, o);
    ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
    errors.push_back(r.outputs.back().error_l1);
    std::printf("nu = %.0f N = %5d L1 = %.4e Linf = %.4e steps = %ld\n", nu, n, errors.back(),
                r.outputs.back().error_linf, r.stats.steps);
  }
  for (std::size_t i = 1; i < meshes.size(); ++i) {
    std::printf("nu = %.0f order %d -> %d: %.3f\n", nu, meshes[i - 1], meshes[i],
                pairwise_order(meshes[i - 1], errors[i - 1], meshes[i], errors[i]));
  }
  const double order = observed_order(meshes, errors);
  std::printf("nu = %.0f order (least squares) = %.3f\n", nu, order);
  // The front cell alone carries an error ~ h * h^(1/(nu-1)): L1 order >= 1 + 1/(nu-1).
  const double front_bound = 1.0 + 1.0 / (nu - 1.0);
  constexpr double kMargin = 0.15;  // the front-cell error oscillates with its position
  EXPECT_GT(order, std::min(front_bound, 2.0) - kMargin);
  EXPECT_LT(order, 2.0 + kMargin);
}

INSTANTIATE_TEST_SUITE_P(PorousMedium, PorousOrder, ::testing::Values(2.0, 3.0));

}  // namespace
}  // namespace anomdiff::nlde
