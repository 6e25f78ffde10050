#include "stats/interval_coverage.hpp"

#include <gtest/gtest.h>

#include <boost/math/distributions/binomial.hpp>

#include "stats/synthetic_tracks.hpp"

namespace anomdiff::stats {
namespace {

// The band's tails are each at most alpha/2, and widening it by one on either side would
// no longer be needed: the defining property of an outward-rounded equal-tail band.
TEST(BinomialAcceptanceBand, HasTailsOfAtMostHalfAlphaAndIsTight) {
  for (int n : {20, 200, 300, 1000}) {
    for (double p : {0.5, 0.9545, 0.95}) {
      constexpr double kAlpha = 1e-3;
      const BinomialBand b = binomial_acceptance_band(n, p, kAlpha);
      const boost::math::binomial dist(n, p);
      const double below = b.low > 0 ? boost::math::cdf(dist, b.low - 1) : 0.0;
      const double above =
          b.high < n ? boost::math::cdf(boost::math::complement(dist, b.high)) : 0.0;
      EXPECT_LE(below, kAlpha / 2) << n << " " << p;
      EXPECT_LE(above, kAlpha / 2) << n << " " << p;
      if (b.low > 0) {
        EXPECT_GT(boost::math::cdf(dist, b.low), kAlpha / 2) << n << " " << p;
      }
      if (b.high < n) {
        EXPECT_GT(boost::math::cdf(boost::math::complement(dist, b.high - 1)), kAlpha / 2)
            << n << " " << p;
      }
    }
  }
}

TEST(BinomialAcceptanceBand, RefusesMeaninglessArguments) {
  EXPECT_THROW((void)binomial_acceptance_band(0, 0.5, 0.01), std::invalid_argument);
  EXPECT_THROW((void)binomial_acceptance_band(10, 1.0, 0.01), std::invalid_argument);
  EXPECT_THROW((void)binomial_acceptance_band(10, 0.5, 0.0), std::invalid_argument);
}

// Brownian tracks have gamma = 1 and 40 tracks pin it to about +-0.1, so no interval reaches
// gamma = 3: the counter counts only intervals that contain the truth.
TEST(ExponentIntervalCoverage, CountsIntervalsThatContainTheTruth) {
  const std::vector<long> lags = {1, 2, 4, 8};
  auto make = [](std::uint64_t seed) { return brownian_tracks(40, 20, 0.5, 1.0, seed); };
  const ExponentCoverage far =
      exponent_interval_coverage({make, MsdKind::kAging, 10, 1}, 3.0, lags);
  EXPECT_EQ(far.sandwich.inside, 0);
  EXPECT_EQ(far.sandwich.trials, 10);
  EXPECT_DOUBLE_EQ(far.sandwich.nominal, 0.95);
}

}  // namespace
}  // namespace anomdiff::stats
