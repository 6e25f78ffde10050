#include "validation/cases/silo_velocity_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "nlde/portable_random.hpp"

namespace anomdiff::validation {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTrueB = 2.2;    // [d] the paper's value
constexpr double kTrueY0 = -3.0;  // [d] a virtual origin below the outlet
constexpr double kFlux = 40.0;    // Q [d^2/tau]
constexpr double kNoise = 0.02;   // [d/tau] per-window noise of a cell's mean
constexpr int kWindows = 10;

// Eq. 6 sampled on the report's grid (2 d cells, x in [-24, 24], y = 1..39), kWindows windows
// with Gaussian noise; `shape` replaces the Gaussian by a law with the same variance.
std::vector<FieldCell> field(bool gaussian, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<FieldCell> cells;
  for (int w = 0; w < kWindows; ++w) {
    for (double y = 1.0; y < 40.0; y += 2.0) {
      for (double x = -24.0; x <= 24.0; x += 2.0) {
        const double v = 2.0 * kTrueB * (y - kTrueY0);  // variance of the profile
        double w_true = 0.0;
        if (gaussian) {
          w_true = kFlux / std::sqrt(2 * kPi * v) * std::exp(-x * x / (2 * v));
        } else {
          // A flat-topped profile of the same width: uniform on |x| < sqrt(3 v).
          w_true = std::abs(x) < std::sqrt(3 * v) ? kFlux / (2 * std::sqrt(3 * v)) : 0.0;
        }
        FieldCell c;
        c.window = w;
        c.t_start = 2.0 * w;
        c.t_end = 2.0 * w + 2.0;
        c.x = x;
        c.y = y;
        c.vy = -(w_true + kNoise * nlde::standard_normal(rng));
        c.samples = 50;
        cells.push_back(c);
      }
    }
  }
  return cells;
}

TEST(VelocityProfile, RecoversBAndTheVirtualOriginOfAGaussianField) {
  const std::vector<std::vector<FieldCell>> runs = {field(true, 1)};
  const std::vector<AveragedCell> avg = average_field(runs, 0.0);
  const VelocityProfileFit fit = fit_velocity_profile(avg, 9.0, 29.0, 23.0);
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_GE(fit.rows.size(), 10u);
  // 4 standard errors: the fit's own error bar, which the test also checks is small.
  EXPECT_NEAR(fit.B, kTrueB, 4 * fit.B_err);
  EXPECT_LT(fit.B_err, 0.1);
  EXPECT_NEAR(fit.y0, kTrueY0, 4 * fit.y0_err);
  // The Gaussian is the truth: chi^2 not rejected (p < 1e-3 happens with probability 1e-3).
  EXPECT_GT(fit.p_value, 1e-3);
  // With z from the outlet plane (y0 = 0) the same rows give a larger B: V = 2B(y + 3).
  EXPECT_GT(fit.B_origin_at_outlet, fit.B);
}

TEST(VelocityProfile, RejectsAFlatToppedProfile) {
  const std::vector<std::vector<FieldCell>> runs = {field(false, 2)};
  const VelocityProfileFit fit = fit_velocity_profile(average_field(runs, 0.0), 9.0, 29.0, 23.0);
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_LT(fit.p_value, 1e-6);
}

TEST(VelocityProfile, AveragesOnlyTheWindowsAfterTheStart) {
  const std::vector<std::vector<FieldCell>> runs = {field(true, 3)};
  const std::vector<AveragedCell> late = average_field(runs, 10.0);  // windows 5..9
  ASSERT_FALSE(late.empty());
  EXPECT_EQ(late.front().windows, kWindows / 2);
  EXPECT_GT(late.front().vy_err, 0.0);
  const std::vector<std::vector<FieldCell>> none = {{}};
  EXPECT_FALSE(fit_velocity_profile(average_field(none, 0.0), 0, 40, 23).ok);
}

}  // namespace
}  // namespace anomdiff::validation
