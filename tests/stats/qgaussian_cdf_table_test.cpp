#include "stats/qgaussian_cdf_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "nlde/qgaussian_sampling.hpp"

namespace anomdiff::stats::detail {
namespace {

// The table against the exact tail probabilities at every point, on both sides, for compact
// (q < 1), Gaussian, and heavy-tailed members; the sample's extremes probe the far tails and the
// sparse gaps there; the dense bulk takes the 2-point rule (gaps ~1e-4 of the scale at 20000
// points, ~2e-5 at 100000), the tails the 4-point one. The header's estimate is ~1e-14 per gap,
// so ~1e-12 after a block's 64 gaps; 1e-11 leaves a factor 10.
TEST(CdfTable, MatchesTheExactTailProbabilitiesEverywhere) {
  WorkerPool pool(2);
  for (double q : {-1.0, 0.4, 0.999, 1.0, 1.001, 1.3, 1.5, 2.2, 2.8}) {
    const nlde::QGaussian g(q, 0.3, 1.7);
    std::mt19937_64 rng(11);
    std::vector<double> x = nlde::sample(g, rng, q == 1.3 ? 100000 : 20000);
    x.push_back(0.3);  // a point at the location
    std::sort(x.begin(), x.end());
    const CdfTable t = tabulate_cdf(g, x, pool);
    ASSERT_EQ(t.lower.size(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double lower = nlde::cdf(g, x[i]), upper = nlde::cdf_complement(g, x[i]);
      // The small tail to 1e-11 relative; the other is 1 - tail, as nlde's own is.
      const double tail = std::min(lower, upper);
      constexpr double kRelative = 1e-11;
      ASSERT_NEAR(t.lower[i], lower, kRelative * std::max(tail, 1e-300) + 1e-15)
          << "q " << q << " x " << x[i];
      ASSERT_NEAR(t.upper[i], upper, kRelative * std::max(tail, 1e-300) + 1e-15)
          << "q " << q << " x " << x[i];
    }
  }
}

TEST(CdfTable, GivesTheSameDigitsOnOneThreadAndTwo) {
  const nlde::QGaussian g(1.6, 0.0, 1.0);
  std::mt19937_64 rng(5);
  std::vector<double> x = nlde::sample(g, rng, 5000);
  std::sort(x.begin(), x.end());
  WorkerPool one(1), two(2);
  const CdfTable a = tabulate_cdf(g, x, one), b = tabulate_cdf(g, x, two);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
}

}  // namespace
}  // namespace anomdiff::stats::detail
