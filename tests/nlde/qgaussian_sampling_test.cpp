// Exact sampling: Kolmogorov-Smirnov against the Boost.Math reference CDF, reproducibility,
// and the moments of the portable variates.
#include "nlde/qgaussian_sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/portable_random.hpp"
#include "stats/kolmogorov_smirnov.hpp"
#include "validation/reference/boost_qgaussian.hpp"

namespace anomdiff::nlde {
namespace {

// Each q is tested at significance 1e-3 with its own fixed seed: with 14 values the chance of
// any false rejection for a correct sampler is 1.4%, and the seeds are fixed, so the outcome is
// deterministic; a wrong transformation (a factor in the scale, a wrong dof) gives p ~ 0 at
// n = 20000.
constexpr double kSignificance = 1e-3;
constexpr std::size_t kSampleSize = 20000;

TEST(QGaussianSampling, PassesKolmogorovSmirnovAgainstBoost) {
  std::uint64_t seed = 1000;
  for (double q :
       {-3.0, -1.0, 0.0, 0.5, 0.9, 1.0 - 1e-4, 1.0, 1.0 + 1e-9, 1.1, 1.5, 1.9, 2.0, 2.5, 2.9}) {
    std::mt19937_64 rng(seed++);
    const QGaussian g(q, 0.3, 1.7);
    const std::vector<double> draws = sample(g, rng, kSampleSize);
    const validation::BoostQGaussian ref{q, 1.7};
    const stats::KsResult ks =
        stats::kolmogorov_smirnov_test(draws, [&](double x) { return ref.cdf(x - 0.3); });
    std::printf("[ks] q = %-12.10g D = %.5f p = %.4f\n", q, ks.statistic, ks.p_value);
    EXPECT_GT(ks.p_value, kSignificance) << "q = " << q;
  }
}

TEST(QGaussianSampling, DetectsAWrongScale) {
  // The power check behind the test above: a 10% scale error moves the CDF by up to
  // 0.1 max|x f(x)| ~ 0.03, i.e. lambda = sqrt(20000) 0.03 ~ 4, far into the rejection region.
  std::mt19937_64 rng(99);
  const std::vector<double> draws = sample(QGaussian(1.5, 0.0, 1.1), rng, kSampleSize);
  const validation::BoostQGaussian ref{1.5, 1.0};
  const stats::KsResult ks =
      stats::kolmogorov_smirnov_test(draws, [&](double x) { return ref.cdf(x); });
  EXPECT_LT(ks.p_value, kSignificance);
}

TEST(QGaussianSampling, IsReproducibleFromTheSeed) {
  std::mt19937_64 a(42), b(42);
  const QGaussian g(1.5);
  EXPECT_EQ(sample(g, a, 100), sample(g, b, 100));
  // A fixed sequence: std::mt19937_64's 10000th output is 9981545732273789042 (C++ standard,
  // [rand.predef]), so uniform_open01 is pinned by the standard too.
  std::mt19937_64 standard_rng;
  standard_rng.discard(9999);
  EXPECT_EQ(standard_rng(), 9981545732273789042ULL);
}

TEST(PortableRandom, GammaVariatesHaveTheRightMoments) {
  // Mean k and variance k of Gamma(k): over n = 2e5 draws the sample mean has standard error
  // sqrt(k/n); we allow 5 standard errors (two-sided p ~ 6e-7 per check).
  constexpr int kDraws = 200000;
  for (double k : {0.3, 1.0, 2.5, 40.0}) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(k * 1000));
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < kDraws; ++i) {
      const double x = core::gamma_variate(k, rng);
      sum += x;
      sum2 += x * x;
    }
    const double mean = sum / kDraws;
    const double var = sum2 / kDraws - mean * mean;
    EXPECT_NEAR(mean, k, 5 * std::sqrt(k / kDraws)) << "k = " << k;
    // Var of the sample variance of Gamma(k): (mu4 - sigma^4)/n with mu4 = 3k^2 + 6k.
    EXPECT_NEAR(var, k, 5 * std::sqrt((2 * k * k + 6 * k) / kDraws)) << "k = " << k;
  }
}

TEST(PortableRandom, UniformsAreInTheOpenInterval) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 100000; ++i) {
    const double u = core::uniform_open01(rng);
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace anomdiff::nlde
