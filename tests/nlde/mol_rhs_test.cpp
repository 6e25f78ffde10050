// The semi-discretisation (nlde/mol_rhs.hpp): the analytic Jacobian against central
// differences of the RHS, exact conservation, and no NaN from undershoots.
#include "nlde/mol_rhs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "core/errors.hpp"
#include "nlde/grid.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::nlde {
namespace {

// A positive, non-symmetric profile on a stretched mesh, so no term cancels by symmetry.
std::vector<double> test_profile(const Grid& g) {
  std::vector<double> p(g.cells());
  for (int i = 0; i < g.cells(); ++i) {
    const double x = g.centres()[i];
    p[i] = 0.2 + std::exp(-(x - 0.3) * (x - 0.3)) * (1.0 + 0.3 * std::sin(3 * x));
  }
  return p;
}

struct JacobianCase {
  double nu;
  double drift;
  BoundaryKind boundary;
  bool half_line;
};

class MolJacobian : public ::testing::TestWithParam<JacobianCase> {};

TEST_P(MolJacobian, MatchesCentralDifferencesOfTheRhs) {
  const JacobianCase c = GetParam();
  const Grid g = make_grid({MeshKind::kSinh, 24, 4.0, 0.7, c.half_line});
  MolEquation e;
  e.nu = c.nu;
  e.D = 0.8;
  e.drift = c.drift;
  e.left = {c.boundary, 0.1};
  e.right = {c.boundary, 0.05};
  const int n = g.cells();
  const std::vector<double> p = test_profile(g);
  std::vector<double> lower(n), diag(n), upper(n);
  mol_jacobian(e, g, p, {lower, diag, upper});
  // Central differences with step 1e-6 p: truncation ~ (1e-6)^2 relative, rounding
  // ~ eps/1e-6 = 2e-10 relative to the largest entry of the row.
  constexpr double kTolerance = 1e-7;
  std::vector<double> plus(n), minus(n);
  for (int j = 0; j < n; ++j) {
    std::vector<double> pp = p, pm = p;
    const double step = 1e-6 * p[j];
    pp[j] += step;
    pm[j] -= step;
    mol_rhs(e, g, 0.0, pp, plus);
    mol_rhs(e, g, 0.0, pm, minus);
    for (int i = 0; i < n; ++i) {
      const double fd = (plus[i] - minus[i]) / (2 * step);
      const double analytic = i == j       ? diag[i]
                              : i == j - 1 ? upper[i]
                              : i == j + 1 ? lower[i]
                                           : 0.0;
      const double row_scale = std::abs(diag[i]) + std::abs(lower[i]) + std::abs(upper[i]);
      EXPECT_NEAR(analytic, fd, kTolerance * row_scale) << "J(" << i << ", " << j << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Regimes,
    MolJacobian,
    ::testing::Values(JacobianCase{0.5, 0.0, BoundaryKind::kZeroFlux, false},
                      JacobianCase{1.0, 0.0, BoundaryKind::kDirichlet, false},
                      JacobianCase{2.0, 0.0, BoundaryKind::kDirichlet, true},
                      JacobianCase{3.0, 1.0 / 4.0, BoundaryKind::kZeroFlux, false},
                      JacobianCase{0.8, 1.0 / 1.8, BoundaryKind::kDirichlet, false}));

TEST(MolRhs, ZeroFluxRhsConservesMassToRounding) {
  const Grid g = make_grid({MeshKind::kSinh, 301, 50.0, 0.5, false});
  for (double nu : {0.5, 1.0, 3.0}) {
    MolEquation e;
    e.nu = nu;
    e.drift = 0.25;
    const std::vector<double> p = test_profile(g);
    std::vector<double> dpdt(g.cells());
    mol_rhs(e, g, 0.0, p, dpdt);
    double sum = 0.0, scale = 0.0;
    for (int i = 0; i < g.cells(); ++i) {
      sum += g.widths()[i] * dpdt[i];
      scale += std::abs(g.widths()[i] * dpdt[i]);
    }
    EXPECT_LT(std::abs(sum), 64 * testing::kEps * scale) << nu;  // telescoping, 300 roundings
  }
}

TEST(MolRhs, NegativeValuesNeverProduceNaN) {
  const Grid g = make_grid({MeshKind::kUniform, 10, 1.0, 1.0, false});
  for (double nu : {0.5, 2.0, 3.0}) {
    MolEquation e;
    e.nu = nu;
    std::vector<double> p = {0.0, -1e-12, 1.0, 0.5, -0.3, 0.0, 0.2, 0.0, -1e-300, 0.0};
    std::vector<double> dpdt(10), lo(10), di(10), up(10);
    mol_rhs(e, g, 0.0, p, dpdt);
    mol_jacobian(e, g, p, {lo, di, up});
    for (int i = 0; i < 10; ++i) {
      EXPECT_TRUE(std::isfinite(dpdt[i]) && std::isfinite(di[i]) && std::isfinite(lo[i]) &&
                  std::isfinite(up[i]))
          << "nu = " << nu << ", cell " << i;
    }
    // A cell at 0 next to positive neighbours gains mass (the scheme is monotone).
    EXPECT_GT(dpdt[5], -1e-300);
  }
}

TEST(MolRhs, RejectsBadEquations) {
  MolEquation e;
  e.nu = 0.0;
  EXPECT_THROW(validate(e), InvalidParameter);
  e.nu = 1.0;
  e.D = -1.0;
  EXPECT_THROW(validate(e), InvalidParameter);
  e.D = 1.0;
  e.right = {BoundaryKind::kDirichlet, -0.1};
  EXPECT_THROW(validate(e), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::nlde
