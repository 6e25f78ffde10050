// Claim 6's analysis of the stationary field on synthetic fields with a known shape: Eq. 6
// (Gaussian, B = 2.2 d, virtual origin 3 d below the outlet), a plug (flat top with shear
// layers, the middle of a silo), and fields that switch from one to the other with height.
//
// Noise: kNoise per window, kWindows windows, so a cell's mean has se = 0.02/sqrt(10) = 0.0063
// d/tau. Each Gaussian row is falsely rejected with probability kRowGaussianP = 0.001, so a band
// of ~11 rows loses a row with probability ~1%; the seeds are fixed, so a test is either always
// right or always wrong. A plug differs from its best Gaussian by ~10% of its height (~0.15
// d/tau), 25 se per cell: its rows are rejected with certainty.
#include "validation/cases/silo_velocity_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "core/portable_random.hpp"

namespace anomdiff::validation {
namespace {

constexpr double kTrueB = 2.2;    // [d] the paper's value
constexpr double kTrueY0 = -3.0;  // [d] a virtual origin below the outlet
constexpr double kFlux = 40.0;    // Q [d^2/tau]
constexpr double kNoise = 0.02;   // [d/tau] per-window noise of a cell's mean
constexpr int kWindows = 10;
constexpr double kXMax = 23.0;     // the wall columns (|x| = 24) left out, as analyse_runs does
constexpr double kOrifice = 11.0;  // near_outlet: the band must start at y <= 11 d

// Eq. 6: the downward speed at (x, y).
double gaussian_speed(double x, double y) {
  const double v = 2.0 * kTrueB * (y - kTrueY0);
  return kFlux / std::sqrt(2 * std::numbers::pi * v) * std::exp(-x * x / (2 * v));
}

// A flat top of half-width 14 d with 3 d shear layers, 1.5 d/tau fast (the campaign's 11 d silo
// at mid height: L = 12-16 d, s = 3 d, ~1.2 d/tau).
double plug_speed(double x, double /*y*/) {
  constexpr double kHalfWidth = 14.0, kEdge = 3.0, kSpeed = 1.5;
  return kSpeed / 2 *
         (std::erf((kHalfWidth - x) / (std::numbers::sqrt2 * kEdge)) +
          std::erf((kHalfWidth + x) / (std::numbers::sqrt2 * kEdge)));
}

// `speed` sampled on the campaign's grid (2 d cells, x in [-24, 24], y = 1..y_top), kWindows
// windows with Gaussian noise.
std::vector<dem::VelocityFieldRow> field(const std::function<double(double, double)>& speed,
                                         std::uint64_t seed,
                                         double y_top = 59.0) {
  std::mt19937_64 rng(seed);
  std::vector<dem::VelocityFieldRow> cells;
  for (int w = 0; w < kWindows; ++w) {
    for (double y = 1.0; y <= y_top; y += 2.0) {
      for (double x = -24.0; x <= 24.0; x += 2.0) {
        dem::VelocityFieldRow c;
        c.window = w;
        c.t_start = 2.0 * w;
        c.t_end = 2.0 * w + 2.0;
        c.x = x;
        c.y = y;
        c.vy = -(speed(x, y) + kNoise * core::standard_normal(rng));
        c.samples = 50;
        cells.push_back(c);
      }
    }
  }
  return cells;
}

VelocityProfileFit analyse(const std::vector<dem::VelocityFieldRow>& cells,
                           double near_outlet = kOrifice) {
  const std::vector<std::vector<dem::VelocityFieldRow>> runs = {cells};
  return fit_velocity_profile(average_field(runs, 0.0), kXMax, near_outlet);
}

void expect_true_b(const VelocityProfileFit& fit) {
  ASSERT_TRUE(fit.width.ok) << fit.width.message;
  EXPECT_TRUE(fit.width_from_band);
  // 4 standard errors (a false failure has probability 6e-5); the error itself must be small.
  EXPECT_NEAR(fit.width.B, kTrueB, 4 * fit.width.B_err);
  EXPECT_LT(fit.width.B_err, 0.1);
  EXPECT_NEAR(fit.width.y0, kTrueY0, 4 * fit.width.y0_err);
  // The band is Gaussian: jointly not rejected either.
  EXPECT_GE(fit.width.p_value, kRowGaussianP);
  // With z from the outlet plane (y0 = 0) the same rows give a larger B: V = 2B(y + 3).
  EXPECT_GT(fit.width.B_origin_at_outlet, fit.width.B);
}

TEST(VelocityProfile, RecoversBAndTheVirtualOriginOfAGaussianField) {
  const VelocityProfileFit fit = analyse(field(gaussian_speed, 1, 39.0));
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_EQ(fit.rows.size(), 20u);
  EXPECT_EQ(fit.band_rows, 20);  // every row
  EXPECT_TRUE(fit.band_ok);
  EXPECT_DOUBLE_EQ(fit.band_low, 1.0);
  EXPECT_DOUBLE_EQ(fit.band_high, 39.0);
  EXPECT_TRUE(std::isnan(fit.rejected_above));
  expect_true_b(fit);
}

// Eq. 6 up to y = 21, a plug above: the band is the Gaussian rows and B is theirs. (The first
// analysis fitted the rows of the tracking window, 36-56 d up in the campaign, here all plug.)
TEST(VelocityProfile, FindsTheGaussianBandBelowAPlug) {
  const VelocityProfileFit fit = analyse(field(
      [](double x, double y) { return y <= 21.0 ? gaussian_speed(x, y) : plug_speed(x, y); }, 2));
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_TRUE(fit.band_ok);
  EXPECT_EQ(fit.band_rows, 11);
  EXPECT_DOUBLE_EQ(fit.band_low, 1.0);
  EXPECT_DOUBLE_EQ(fit.band_high, 21.0);
  EXPECT_DOUBLE_EQ(fit.rejected_above, 23.0);
  for (const ProfileRow& r : fit.rows) {
    EXPECT_EQ(r.shape, r.y <= 21.0 ? RowShape::kGaussian : RowShape::kPlug) << "y = " << r.y;
  }
  EXPECT_DOUBLE_EQ(fit.plug_low, 23.0);
  expect_true_b(fit);
  const std::string text = describe(fit);
  EXPECT_NE(text.find("y = 1-21 d (11 rows)"), std::string::npos) << text;
  EXPECT_NE(text.find("from y = 23 d up"), std::string::npos) << text;
}

// An exit region (plug rows at y = 1, 3) below the Gaussian: the band starts at y = 5, inside
// one orifice width of the outlet; with near_outlet = 3 d it would start too high and there is
// no band.
TEST(VelocityProfile, TheBandMustStartNearTheOutlet) {
  const std::vector<dem::VelocityFieldRow> cells =
      field([](double x,
               double y) { return y <= 3.0 || y > 21.0 ? plug_speed(x, y) : gaussian_speed(x, y); },
            3);
  const VelocityProfileFit fit = analyse(cells);
  EXPECT_TRUE(fit.band_ok);
  EXPECT_DOUBLE_EQ(fit.band_low, 5.0);
  EXPECT_DOUBLE_EQ(fit.band_high, 21.0);
  EXPECT_NE(describe(fit).find("rejected at y = 1-3 d and from y = 23 d up"), std::string::npos)
      << describe(fit);
  expect_true_b(fit);
  const VelocityProfileFit high = analyse(cells, 3.0);
  EXPECT_EQ(high.band_rows, 0);
  EXPECT_FALSE(high.band_ok);
  EXPECT_FALSE(high.width_from_band);
}

// A plug at every height (the campaign's silo away from the outlet): no Gaussian row, every row
// a plug; the width fit over the near-outlet rows is for information only.
TEST(VelocityProfile, APlugEverywhereHasNoGaussianBand) {
  const VelocityProfileFit fit = analyse(field(plug_speed, 4));
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_EQ(fit.band_rows, 0);
  EXPECT_FALSE(fit.band_ok);
  EXPECT_EQ(fit.gaussian_rows, 0);
  EXPECT_EQ(fit.plug_rows, static_cast<int>(fit.rows.size()));
  for (const ProfileRow& r : fit.rows) {
    ASSERT_TRUE(r.plug_fitted);
    // The plug's parameters within 0.1 d: the fit is exact up to the noise.
    EXPECT_NEAR(r.plug_half_width, 14.0, 0.1);
    EXPECT_NEAR(r.plug_edge, 3.0, 0.1);
    EXPECT_LT(r.p_value, 1e-6);
  }
  EXPECT_FALSE(fit.width_from_band);
}

// A flat top with sharp edges (uniform on |x| < sqrt(3 V)) of Eq. 6's variance.
TEST(VelocityProfile, RejectsAFlatToppedProfile) {
  const VelocityProfileFit fit = analyse(field(
      [](double x, double y) {
        const double v = 2.0 * kTrueB * (y - kTrueY0);
        return std::abs(x) < std::sqrt(3 * v) ? kFlux / (2 * std::sqrt(3 * v)) : 0.0;
      },
      5, 39.0));
  ASSERT_TRUE(fit.ok) << fit.message;
  // (Rows high enough for the top to span every cell are flat, and a flat row is a very wide
  // Gaussian: only the near-outlet rows are rejected.)
  EXPECT_EQ(fit.band_rows, 0);
  EXPECT_FALSE(fit.band_ok);
}

TEST(VelocityProfile, AveragesOnlyTheWindowsAfterTheStart) {
  const std::vector<std::vector<dem::VelocityFieldRow>> runs = {field(gaussian_speed, 6, 39.0)};
  const std::vector<AveragedCell> late = average_field(runs, 10.0);  // windows 5..9
  ASSERT_FALSE(late.empty());
  EXPECT_EQ(late.front().windows, kWindows / 2);
  EXPECT_GT(late.front().vy_err, 0.0);
  const std::vector<std::vector<dem::VelocityFieldRow>> none = {{}};
  EXPECT_FALSE(fit_velocity_profile(average_field(none, 0.0), kXMax, kOrifice).ok);
}

}  // namespace
}  // namespace anomdiff::validation
