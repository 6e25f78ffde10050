#include "stats/kolmogorov_smirnov.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/portable_random.hpp"

namespace anomdiff::stats {
namespace {

// Reference values of the Kolmogorov distribution K(x) = 1 - Q(x), from Marsaglia, Tsang &
// Wang, J. Stat. Softw. 8(18) (2003), and the classical critical values of Smirnov's table
// (K(1.3581) = 0.95, K(1.6276) = 0.99), given there to 4-5 significant digits.
TEST(KolmogorovSurvival, MatchesTabulatedValues) {
  constexpr double kTableDigits = 5e-5;  // the table's 4-5 significant digits
  EXPECT_NEAR(kolmogorov_survival(1.3581), 0.05, kTableDigits);
  EXPECT_NEAR(kolmogorov_survival(1.6276), 0.01, kTableDigits);
  EXPECT_NEAR(kolmogorov_survival(1.0), 0.2699996717, 1e-9);  // 1 - 0.7300003283 (10 digits)
  EXPECT_NEAR(kolmogorov_survival(0.5), 0.9639452437, 1e-9);
  EXPECT_EQ(kolmogorov_survival(0.0), 1.0);
}

TEST(KolmogorovSurvival, BothSeriesAgreeWhereTheySwitch) {
  // Either series converges to rounding at lambda = 1; a mismatch would mean a wrong term.
  const double below = kolmogorov_survival(std::nextafter(1.0, 0.0));
  const double at = kolmogorov_survival(1.0);
  EXPECT_NEAR(below, at, 1e-14);
}

TEST(KolmogorovSmirnovTest, HasTheNominalSizeOnUniformSamples) {
  // Under the null, P(p < 0.05) = 0.05. Over 400 samples the count of rejections is
  // Binomial(400, 0.05): mean 20, sd 4.36; +-4 sd = [2.6, 37.4] fails by chance with p < 1e-4.
  constexpr int kRepetitions = 400;
  std::mt19937_64 rng(20261213);
  int rejections = 0;
  for (int r = 0; r < kRepetitions; ++r) {
    std::vector<double> sample(200);
    for (double& x : sample) x = core::uniform_open01(rng);
    const KsResult result = kolmogorov_smirnov_test(sample, [](double x) { return x; });
    if (result.p_value < 0.05) ++rejections;
  }
  EXPECT_GE(rejections, 3);
  EXPECT_LE(rejections, 37);
}

TEST(KolmogorovSmirnovTest, RejectsAWrongDistribution) {
  std::mt19937_64 rng(7);
  std::vector<double> sample(2000);
  for (double& x : sample) x = core::uniform_open01(rng);
  // Against F(x) = x^2 the sup distance is 1/4 (at x = 1/2): lambda ~ 11, p ~ 0.
  const KsResult result = kolmogorov_smirnov_test(sample, [](double x) { return x * x; });
  EXPECT_NEAR(result.statistic, 0.25, 0.05);
  EXPECT_LT(result.p_value, 1e-10);
}

TEST(KolmogorovSmirnovTest, RefusesAnEmptySample) {
  EXPECT_THROW((void)kolmogorov_smirnov_test({}, [](double x) { return x; }),
               std::invalid_argument);
}

}  // namespace
}  // namespace anomdiff::stats
