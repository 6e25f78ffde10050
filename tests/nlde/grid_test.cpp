// Meshes (nlde/grid.hpp): geometry, symmetry, and the discrete moments.
#include "nlde/grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::nlde {
namespace {

TEST(Grid, UniformMeshIsSymmetricAndCoversTheDomain) {
  const Grid g = make_grid({MeshKind::kUniform, 5, 2.0, 1.0, false});
  ASSERT_EQ(g.cells(), 5);
  EXPECT_EQ(g.faces().front(), -2.0);
  EXPECT_EQ(g.faces().back(), 2.0);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(g.widths()[i], 0.8, 4 * testing::kEps);  // one rounding per face
    EXPECT_EQ(g.centres()[i], -g.centres()[4 - i]);      // exact mirror image
  }
}

TEST(Grid, SinhMeshStretchesGeometricallyInTheTails) {
  const Grid g = make_grid({MeshKind::kSinh, 200, 1e6, 1.0, false});
  EXPECT_EQ(g.faces()[100], 0.0);
  const double ds = 2 * std::asinh(1e6) / 200;
  // Near 0: h ~ w ds; far out: neighbouring cells grow by exp(ds).
  constexpr double kRounding = 1e-12;  // asinh/sinh of arguments up to 1e6: ~1e6 * eps
  EXPECT_NEAR(g.widths()[100], std::sinh(ds), kRounding);
  // Corrections to the ratio e^ds are ~ e^(-2 s) ~ 1e-12 at |x| ~ 1e6, plus rounding.
  EXPECT_NEAR(g.widths()[199] / g.widths()[198], std::exp(ds), 1e-9);
}

TEST(Grid, HalfLineMassAndMomentCountTheMirrorImage) {
  const Grid full = make_grid({MeshKind::kUniform, 4, 1.0, 1.0, false});
  const Grid half = make_grid({MeshKind::kUniform, 2, 1.0, 1.0, true});
  const std::vector<double> pf = {1.0, 2.0, 2.0, 1.0};
  const std::vector<double> ph = {2.0, 1.0};
  constexpr double kTolerance = 8 * testing::kEps;  // sums of four products
  EXPECT_NEAR(total_mass(full, pf), total_mass(half, ph), kTolerance);
  EXPECT_NEAR(second_moment(full, pf), second_moment(half, ph), kTolerance);
  // Piecewise constant p = 1 on [-1, 1]: integral of x^2 is 2/3 exactly.
  EXPECT_NEAR(second_moment(full, std::vector<double>(4, 1.0)), 2.0 / 3.0, kTolerance);
}

TEST(Grid, RejectsBadMeshes) {
  EXPECT_THROW(Grid({0.0, 1.0, 1.0}), InvalidParameter);
  EXPECT_THROW(Grid({0.0, NAN}), InvalidParameter);
  EXPECT_THROW(Grid({-1.0, 1.0}, true), InvalidParameter);
  EXPECT_THROW((void)make_grid({MeshKind::kUniform, 2, 1.0, 1.0, false}), InvalidParameter);
  EXPECT_THROW((void)make_grid({MeshKind::kSinh, 10, 1.0, -1.0, false}), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::nlde
