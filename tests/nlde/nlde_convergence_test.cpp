// Observed order of accuracy in L1 against the exact cell averages of the source solution
// (issue requirement: 2 +- 0.1 for nu in {0.5, 0.8, 1} on >= 4 meshes), and a manufactured
// solution that shows order 2 without the exact solution, including the porous-medium
// exponents (the front, not the scheme, limits the order there: nlde_porous_order_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "nlde/manufactured_solution.hpp"
#include "nlde/mol_solver.hpp"
#include "nlde/nlde_solve.hpp"
#include "nlde/observed_order.hpp"

namespace anomdiff::nlde {
namespace {

const std::vector<int> kMeshes = {50, 100, 200, 400};  // half-line cells, refined by 2
constexpr double kOrderTolerance = 0.1;                // the 2 +- 0.1

class ExactConvergence : public ::testing::TestWithParam<double> {};

TEST_P(ExactConvergence, SecondOrderInL1AgainstExactCellAverages) {
  const double nu = GetParam();
  std::vector<double> errors;
  for (int n : kMeshes) {
    NldeProblem p;
    p.nu = nu;
    p.t0 = 1.0;
    p.times = {10.0};
    p.cells = n;
    p.half_line = true;
    p.mode = SolveMode::kPhysical;  // the second-order scheme in x (self-similar: its own test)
    SolverOptions o;
    o.rtol = 1e-11;  // time error ~1e-11 relative, far below the finest L1 error (~1e-5)
    const NldeResult r = solve(p, o);
    ASSERT_EQ(r.status, SolveStatus::kSuccess) << r.message;
    errors.push_back(r.outputs.back().error_l1);
  }
  const double order = observed_order(kMeshes, errors);
  std::printf("nu = %.2f  L1 errors:", nu);
  for (double e : errors) std::printf(" %.3e", e);
  std::printf("  order (least squares) = %.3f\n", order);
  EXPECT_NEAR(order, 2.0, kOrderTolerance) << "nu = " << nu;
  for (std::size_t i = 1; i < kMeshes.size(); ++i) {
    EXPECT_NEAR(pairwise_order(kMeshes[i - 1], errors[i - 1], kMeshes[i], errors[i]), 2.0,
                kOrderTolerance)
        << "nu = " << nu << ", meshes " << kMeshes[i - 1] << " -> " << kMeshes[i];
  }
}

INSTANTIATE_TEST_SUITE_P(FastAndLinear, ExactConvergence, ::testing::Values(0.5, 0.8, 1.0));

// The manufactured solution of nlde/manufactured_solution.hpp (a source makes the cosine
// profile exact), on four meshes refined by 2.
struct ManufacturedCase {
  double nu;
  MeshKind mesh;
};

class ManufacturedConvergence : public ::testing::TestWithParam<ManufacturedCase> {};

TEST_P(ManufacturedConvergence, SecondOrderWithASource) {
  const ManufacturedCase c = GetParam();
  const std::vector<int> meshes = {25, 50, 100, 200};
  const std::vector<double> errors = manufactured_l1_errors({c.nu}, c.mesh, meshes);
  const double order = observed_order(meshes, errors);
  std::printf("manufactured nu = %.1f %s mesh: L1 %.3e -> %.3e, order = %.3f\n", c.nu,
              to_string(c.mesh), errors.front(), errors.back(), order);
  EXPECT_NEAR(order, 2.0, kOrderTolerance);
}

INSTANTIATE_TEST_SUITE_P(Regimes,
                         ManufacturedConvergence,
                         ::testing::Values(ManufacturedCase{0.5, MeshKind::kUniform},
                                           ManufacturedCase{1.0, MeshKind::kSinh},
                                           ManufacturedCase{2.0, MeshKind::kUniform},
                                           ManufacturedCase{3.0, MeshKind::kSinh}));

}  // namespace
}  // namespace anomdiff::nlde
