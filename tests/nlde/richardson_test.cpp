// Richardson extrapolation (nlde/richardson.hpp) and the fourth-order profiles of solve()
// (NldeProblem::order = 4): observed order 4 +- 0.2 (the bound) against the exact
// source solution and against the manufactured solution; the accuracy controller
// (SolverOptions::accuracy) reaches the L1 it is asked for and estimates it.
#include "nlde/richardson.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/errors.hpp"
#include "nlde/manufactured_solution.hpp"
#include "nlde/nlde_solve.hpp"
#include "nlde/observed_order.hpp"

namespace anomdiff::nlde {
namespace {

constexpr double kOrderTolerance = 0.2;  // the 4 +- 0.2

TEST(Richardson, RestrictsByWidthAndRemovesAnHSquaredError) {
  const Grid fine({0.0, 1.0, 3.0, 4.0, 8.0});
  const std::vector<double> v = {1.0, 4.0, 2.0, 5.0};
  const std::vector<double> r = restrict_to_coarse(fine, v);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0], (1.0 * 1.0 + 2.0 * 4.0) / 3.0);
  EXPECT_DOUBLE_EQ(r[1], (1.0 * 2.0 + 4.0 * 5.0) / 5.0);
  // C = p + a H^2, F = p + a (H/2)^2: the extrapolation returns p (to rounding).
  const std::vector<double> p = {0.3, 0.7};
  const std::vector<double> coarse = {p[0] + 0.5, p[1] - 0.25};
  const std::vector<double> finer = {p[0] + 0.125, p[1] - 0.0625};
  const std::vector<double> e = richardson_extrapolate(coarse, finer, 2.0);
  EXPECT_NEAR(e[0], p[0], 4e-16);
  EXPECT_NEAR(e[1], p[1], 4e-16);
  const std::vector<double> three = {1.0, 2.0, 3.0};
  const std::vector<double> one = {1.0};
  EXPECT_THROW((void)restrict_to_coarse(Grid({0.0, 1.0, 2.0, 3.0}), three), InvalidParameter);
  EXPECT_THROW((void)richardson_extrapolate(coarse, one, 2.0), InvalidParameter);
}

TEST(Richardson, MeshesOfNAndTwoNAreNested) {
  for (MeshKind kind : {MeshKind::kUniform, MeshKind::kSinh}) {
    for (bool half_line : {true, false}) {
      const MeshSpec coarse{kind, 37, 50.0, 0.3, half_line};
      MeshSpec fine = coarse;
      fine.cells = 74;
      EXPECT_TRUE(is_nested(make_grid(coarse), make_grid(fine))) << to_string(kind);
      fine.cells = 76;
      EXPECT_FALSE(is_nested(make_grid(coarse), make_grid(fine)));
    }
  }
}

// The exact source solution at T = 1000 (t0 = 1) in the default (self-similar) mode, half
// line. The domain leaves out 1e-13 of the mass, far below the finest error (~1e-9), and rtol
// 1e-11 keeps the time error below it too.
std::vector<double> exact_errors(double nu, const std::vector<int>& meshes, int order) {
  std::vector<double> errors;
  for (int n : meshes) {
    NldeProblem p;
    p.nu = nu;
    p.times = {1000.0};
    p.cells = n;
    p.half_line = true;
    p.order = order;
    p.tail_fraction = 1e-13;
    SolverOptions o;
    o.rtol = 1e-11;
    const NldeResult r = solve(p, o);
    EXPECT_EQ(r.status, SolveStatus::kSuccess) << r.message;
    EXPECT_TRUE(r.self_similar);
    errors.push_back(r.outputs.back().error_l1);
  }
  return errors;
}

class FourthOrderExact : public ::testing::TestWithParam<double> {};

TEST_P(FourthOrderExact, ObservedOrderIsFour) {
  const double nu = GetParam();
  const std::vector<int> meshes = {50, 100, 200, 400};
  const std::vector<double> errors = exact_errors(nu, meshes, 4);
  std::printf("nu = %.1f, order 4 (extrapolated), L1:", nu);
  for (double e : errors) std::printf(" %.3e", e);
  const double order = observed_order(meshes, errors);
  std::printf("  order (least squares) %.3f\n", order);
  EXPECT_NEAR(order, 4.0, kOrderTolerance);
  for (std::size_t i = 1; i < meshes.size(); ++i) {
    EXPECT_NEAR(pairwise_order(meshes[i - 1], errors[i - 1], meshes[i], errors[i]), 4.0,
                kOrderTolerance)
        << "meshes " << meshes[i - 1] << " -> " << meshes[i];
  }
}

INSTANTIATE_TEST_SUITE_P(FastAndLinear, FourthOrderExact, ::testing::Values(0.5, 1.0));

struct ManufacturedCase {
  double nu;
  MeshKind mesh;
};

class FourthOrderManufactured : public ::testing::TestWithParam<ManufacturedCase> {};

// The smooth manufactured solution has no front, so the extrapolation is fourth order for the
// porous-medium exponents too: what limits them with the exact solution is the front.
TEST_P(FourthOrderManufactured, ObservedOrderIsFour) {
  const ManufacturedCase c = GetParam();
  const std::vector<int> meshes = {20, 40, 80, 160};
  const std::vector<double> errors = manufactured_l1_errors({c.nu}, c.mesh, meshes, 4);
  const double order = observed_order(meshes, errors);
  std::printf("manufactured nu = %.1f %s mesh, order 4: L1 %.3e -> %.3e, order = %.3f\n", c.nu,
              to_string(c.mesh), errors.front(), errors.back(), order);
  EXPECT_NEAR(order, 4.0, kOrderTolerance);
}

INSTANTIATE_TEST_SUITE_P(Regimes,
                         FourthOrderManufactured,
                         ::testing::Values(ManufacturedCase{0.5, MeshKind::kUniform},
                                           ManufacturedCase{1.0, MeshKind::kSinh},
                                           ManufacturedCase{2.0, MeshKind::kUniform}));

TEST(FourthOrder, RejectsAPorousMediumFront) {
  NldeProblem p;
  p.nu = 2.0;
  p.order = 4;
  EXPECT_THROW(validate(p), InvalidParameter);
  p.nu = 1.0;
  p.order = 3;
  EXPECT_THROW(validate(p), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::nlde
