// The likelihood's series kernel on every Highway dispatch target this CPU supports against the
// one-point expressions of its header, bit for bit; and the whole likelihood, its gradient and
// Hessian the same on every target.
#include "stats/likelihood_series_kernel.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "stats/qgaussian_fit.hpp"

namespace anomdiff::stats::detail {
namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Points of a chunk with |a| up to just below kSeriesBelow, both signs of eps and of u.
SeriesChunk random_chunk(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-4.0, 4.0);
  SeriesChunk c{};
  const double eps = (seed % 2 == 0 ? 1.0 : -1.0) * kSeriesBelow / 16.5;
  for (std::size_t i = 0; i < kChunk; ++i) {
    c.u[i] = uniform(rng);
    c.w[i] = c.u[i] * c.u[i];
    c.a[i] = eps * c.w[i];
  }
  return c;
}

TEST(LikelihoodSeriesKernel, EveryDispatchTargetEqualsTheOnePointExpressionsBitForBit) {
  const std::vector<std::int64_t> targets = series_kernel_targets();
  ASSERT_FALSE(targets.empty());
  const std::string best = series_kernel_target();
  for (const std::int64_t target : targets) {
    force_series_kernel_target(target);
    const std::string name = series_kernel_target();
    for (const bool hessian : {false, true}) {
      for (const std::size_t n : {kChunk, std::size_t{61}, std::size_t{1}}) {  // remainders
        SeriesChunk c = random_chunk(n + (hessian ? 100 : 0));
        series_chunk_terms(n, hessian, c);
        for (std::size_t i = 0; i < n; ++i) {
          const double u = c.u[i], w = c.w[i], a = c.a[i];
          ASSERT_LT(std::abs(a), kSeriesBelow);
          const double dL_dw = -1.0 / (1.0 - a);
          EXPECT_TRUE(same_bits(c.L[i], -w * horner(kSeriesL, a))) << name << " " << i;
          EXPECT_TRUE(same_bits(c.dL_deps[i], -w * w * horner(kSeriesD, a))) << name << " " << i;
          EXPECT_TRUE(same_bits(c.dL_dw[i], dL_dw)) << name << " " << i;
          EXPECT_TRUE(same_bits(c.u_dL_dw[i], u * dL_dw)) << name << " " << i;
          EXPECT_TRUE(same_bits(c.w_dL_dw[i], w * dL_dw)) << name << " " << i;
          if (!hessian) continue;
          const double r2 = dL_dw * dL_dw;
          EXPECT_TRUE(same_bits(c.d2L_deps2[i], -w * w * w * horner(kSeriesH, a))) << name;
          EXPECT_TRUE(same_bits(c.w_r2[i], w * r2)) << name << " " << i;
          EXPECT_TRUE(same_bits(c.uw_r2[i], u * w * r2)) << name << " " << i;
          EXPECT_TRUE(same_bits(c.ww_r2[i], w * w * r2)) << name << " " << i;
        }
      }
    }
  }
  force_series_kernel_target(0);
  EXPECT_EQ(series_kernel_target(), best);  // the mock is undone
}

// Gaussian points near q = 1 (every chunk in the kernel, bar those with a far point) and at
// q = 1.4 (none): the likelihood's value, gradient and Hessian have the same digits on every
// target, the series chunks' and the others' alike.
TEST(LikelihoodSeriesKernel, TheLikelihoodIsTheSameOnEveryTarget) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::vector<double> x(20000);
  for (double& v : x) v = normal(rng);
  for (const double q : {1.0004, 0.9991, 1.4}) {
    const Eigen::Vector3d theta(q, 0.01, -0.02);
    std::vector<double> values;
    std::vector<Eigen::Vector3d> gradients;
    std::vector<Eigen::Matrix3d> hessians;
    for (const std::int64_t target : series_kernel_targets()) {
      force_series_kernel_target(target);
      Eigen::Vector3d g;
      Eigen::Matrix3d H;
      values.push_back(qgaussian_negative_log_likelihood(x, theta, &g, 1, &H));
      gradients.push_back(g);
      hessians.push_back(H);
    }
    force_series_kernel_target(0);
    for (std::size_t t = 1; t < values.size(); ++t) {
      EXPECT_TRUE(same_bits(values[t], values[0])) << "q " << q << " target " << t;
      for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(same_bits(gradients[t](i), gradients[0](i))) << "q " << q;
        for (int j = 0; j < 3; ++j) EXPECT_TRUE(same_bits(hessians[t](i, j), hessians[0](i, j)));
      }
    }
  }
}

}  // namespace
}  // namespace anomdiff::stats::detail
