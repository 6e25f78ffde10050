// stats/log_lags.hpp: the one log-spaced lag generator. It replaced three written three ways
// (round(max^f), round(A (B/A)^f), round(exp((1-f) log lo + f log hi))); they agree on every
// range checked here, so no caller's lags moved.
#include "stats/log_lags.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace anomdiff::stats {
namespace {

std::vector<long> by_exp_log(long lo, long hi, long count) {
  std::vector<long> lags;
  for (long i = 0; i < count; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(count - 1);
    const long lag = std::lround(std::exp(std::log(static_cast<double>(lo)) * (1 - f) +
                                          std::log(static_cast<double>(hi)) * f));
    if (lags.empty() || lag > lags.back()) lags.push_back(lag);
  }
  return lags;
}

TEST(LogSpacedLags, AgreesWithTheFormsItReplaced) {
  for (long lo : {1L, 2L, 3L, 7L, 16L}) {
    for (long hi = lo + 1; hi <= 3000; ++hi) {
      for (long count : {8L, 12L, 24L}) {
        ASSERT_EQ(log_spaced_lags(lo, hi, count), by_exp_log(lo, hi, count))
            << lo << ".." << hi << ", " << count;
      }
    }
  }
}

TEST(LogSpacedLags, EndsAtTheBoundsAndDropsRepeats) {
  EXPECT_EQ(log_spaced_lags(1, 16, 5), (std::vector<long>{1, 2, 4, 8, 16}));
  EXPECT_EQ(log_spaced_lags(1, 3, 12), (std::vector<long>{1, 2, 3}));
  EXPECT_EQ(log_spaced_lags(5, 5, 3), (std::vector<long>{5}));
  EXPECT_EQ(log_spaced_lags(1, 40, 1), (std::vector<long>{40}));
  EXPECT_TRUE(log_spaced_lags(0, 10, 4).empty());
  EXPECT_TRUE(log_spaced_lags(10, 9, 4).empty());
  EXPECT_TRUE(log_spaced_lags(1, 10, 0).empty());
}

}  // namespace
}  // namespace anomdiff::stats
