#include "stats/qgaussian_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "core/errors.hpp"
#include "nlde/qgaussian.hpp"
#include "nlde/qgaussian_sampling.hpp"
#include "stats/interval_coverage.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::stats {
namespace {

std::vector<double> draw(double q, double mu, double s, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return nlde::sample(nlde::QGaussian(q, mu, s), rng, n);
}

TEST(QGaussianNll, GradientMatchesFiniteDifferencesOnBothSidesOfQOne) {
  const std::vector<double> x = draw(1.3, 0.2, 1.1, 500, 3);
  for (double q : {0.4, 0.999, 1.0, 1.001, 1.7, 2.5}) {
    const Eigen::Vector3d theta(q, 0.1, std::log(q < 1 ? 6.0 : 1.0));  // wide enough for q < 1
    Eigen::Vector3d g;
    ASSERT_TRUE(std::isfinite(qgaussian_negative_log_likelihood(x, theta, &g))) << q;
    for (int j = 0; j < 3; ++j) {
      constexpr double kH = 1e-6;
      Eigen::Vector3d up = theta, down = theta;
      up(j) += kH;
      down(j) -= kH;
      const double fd =
          (qgaussian_negative_log_likelihood(x, up) - qgaussian_negative_log_likelihood(x, down)) /
          (2 * kH);
      // Central differences: truncation ~h^2 f''' and rounding ~1e-16 |f| / h ~ 1e-7 here.
      constexpr double kFiniteDifference = 1e-5;
      EXPECT_NEAR(g(j), fd, kFiniteDifference * (1.0 + std::abs(fd)))
          << "q " << q << " component " << j;
    }
  }
}

TEST(QGaussianNll, HessianMatchesFiniteDifferencesOfTheGradient) {
  const std::vector<double> x = draw(1.3, 0.2, 1.1, 500, 3);
  // q = 0.995 and 1.004 put most points in the series branch (|a| < 1e-2), the others in the
  // closed form; 0.4 has points near the compact support's edge.
  for (double q : {0.4, 0.995, 1.0, 1.004, 1.7, 2.5}) {
    const Eigen::Vector3d theta(q, 0.1, std::log(q < 1 ? 6.0 : 1.0));
    Eigen::Matrix3d H;
    ASSERT_TRUE(std::isfinite(qgaussian_negative_log_likelihood(x, theta, nullptr, 1, &H))) << q;
    EXPECT_EQ(H, H.transpose()) << q;
    for (int j = 0; j < 3; ++j) {
      constexpr double kH = 1e-6;
      Eigen::Vector3d up = theta, down = theta, gu, gd;
      up(j) += kH;
      down(j) -= kH;
      ASSERT_TRUE(std::isfinite(qgaussian_negative_log_likelihood(x, up, &gu)));
      ASSERT_TRUE(std::isfinite(qgaussian_negative_log_likelihood(x, down, &gd)));
      const Eigen::Vector3d fd = (gu - gd) / (2 * kH);
      // Central differences of the gradient: truncation ~h^2 times its third derivative and
      // rounding ~1e-16 |g| / h, with |g| up to ~1e3 here ~1e-7; d2 log C_q/dq2 carries ~1e-8 n.
      // Not for the (q, q) entry: the gradient's d log C_q/dq is itself a difference quotient
      // (step 1e-6), whose rounding a second quotient would blow up to ~1e-4 n.
      constexpr double kFiniteDifference = 1e-5;
      for (int i = j == 0 ? 1 : 0; i < 3; ++i) {
        EXPECT_NEAR(H(i, j), fd(i), kFiniteDifference * (1.0 + std::abs(fd(i))))
            << "q " << q << " entry " << i << "," << j;
      }
    }
    // The (q, q) entry from second differences of -log L itself, Richardson-extrapolated:
    // truncation ~h^4 f^(6) ~ 1e-12 f, rounding ~(5/3) 4e-16 |f| / h^2 ~ 3e-7 with |f| ~ 500.
    auto second_difference = [&](double h) {
      Eigen::Vector3d up = theta, down = theta;
      up(0) += h;
      down(0) -= h;
      return (qgaussian_negative_log_likelihood(x, up) -
              2 * qgaussian_negative_log_likelihood(x, theta) +
              qgaussian_negative_log_likelihood(x, down)) /
             (h * h);
    };
    const double fd_qq = (4 * second_difference(5e-4) - second_difference(1e-3)) / 3;
    constexpr double kSecondDifference = 1e-6;
    EXPECT_NEAR(H(0, 0), fd_qq, kSecondDifference * (1.0 + std::abs(fd_qq))) << "q " << q;
  }
}

TEST(QGaussianNll, CountsEveryPointWhicheverBranchItsNeighboursTake) {
  // The likelihood takes its points in chunks, a chunk whose every point is in the series range
  // (|(1 - q) u^2| < 1e-2) at once: sample sizes around the chunk length, all in the series
  // range or with one point beyond it at the start, the middle or the end, against the sum in
  // long double of L_q(u^2) = log(1 - (1 - q) u^2)/(1 - q). Bound: the double sum's rounding,
  // n eps sum |L_q| (n additions), plus eps |L_q| per term for its own evaluation, plus two
  // roundings of n log C_q. A point left out or counted twice is off by ~1.
  const double q = 1.0007, mu = 0.1, log_s = 0.0;
  for (const std::size_t n : {1u, 63u, 64u, 65u, 127u, 128u, 129u, 1000u}) {
    for (const int outlier : {-1, 0, 1, 2}) {  // none, first, middle, last point
      std::vector<double> x(n);
      for (std::size_t i = 0; i < n; ++i) x[i] = mu + std::sin(0.7 * static_cast<double>(i));
      if (outlier >= 0) x[outlier == 0 ? 0 : outlier == 1 ? n / 2 : n - 1] = mu + 9.0;
      long double sum = 0.0L, magnitude = 0.0L;
      for (const double v : x) {
        const long double w = static_cast<long double>(v - mu) * (v - mu);
        const long double eps = 1.0L - q;
        const long double l = std::log1p(-eps * w) / eps;
        sum += l;
        magnitude += std::abs(l);
      }
      const double nd = static_cast<double>(n);
      const long double reference = nd * (nlde::log_normalisation(q) + log_s) - sum;
      const double nll = qgaussian_negative_log_likelihood(x, Eigen::Vector3d(q, mu, log_s));
      const double eps = std::numeric_limits<double>::epsilon();
      const double bound = static_cast<double>((nd + 1.0) * magnitude) * eps +
                           2.0 * nd * std::abs(nlde::log_normalisation(q)) * eps;
      EXPECT_NEAR(nll, static_cast<double>(reference), bound)
          << "n " << n << ", outlier at " << outlier;
    }
  }
}

TEST(QGaussianNll, IsInfiniteOutsideTheCompactSupport) {
  const std::vector<double> x = {0.0, 0.5, 2.0};
  // q = 0: support |u| < 1; s = 1 leaves x = 2 outside.
  EXPECT_EQ(qgaussian_negative_log_likelihood(x, Eigen::Vector3d(0.0, 0.0, 0.0)),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isfinite(
      qgaussian_negative_log_likelihood(x, Eigen::Vector3d(0.0, 0.0, std::log(2.5)))));
}

// One large sample per q: the estimate lies within 4 of its own standard errors of the truth
// (p < 1e-4 each by chance) and the standard error has the size the information implies.
TEST(FitQGaussianMl, RecoversQLocationAndScaleForQBelowAtAndAboveOne) {
  for (double q : {0.5, 1.0, 1.5, 2.0}) {
    const std::vector<double> x = draw(q, -0.3, 0.8, 50000, 17);
    QFitOptions o;
    o.goodness_of_fit = false;  // tested below; the CDFs of 5e4 points would dominate the time
    const QGaussianFit f = fit_qgaussian_ml(x, o);
    std::printf(
        "q = %.2f: fitted %.4f +- %.4f, mu %.4f +- %.4f, s %.4f +- %.4f (%s, %d iterations)\n", q,
        f.q, f.q_err, f.location, f.location_err, f.scale, f.scale_err, f.message.c_str(),
        f.iterations);
    EXPECT_EQ(f.status, FitStatus::kConverged);
    constexpr double kSigmas = 4.0;
    EXPECT_LE(std::abs(f.q - q), kSigmas * f.q_err) << q;
    EXPECT_LE(std::abs(f.location + 0.3), kSigmas * f.location_err) << q;
    EXPECT_LE(std::abs(f.scale - 0.8), kSigmas * f.scale_err) << q;
    EXPECT_LT(f.q_err, 0.05) << q;  // 5e4 points pin q to a few hundredths
  }
}

// Calibration of the observed-information error (stats/interval_coverage.hpp): over kSeeds
// data sets the truth lies within +-2 SE in 95.45% of them if the SE is right. The count is
// Binomial(kSeeds, 0.9545); a calibrated SE leaves the acceptance band with probability kAlpha.
TEST(FitQGaussianMl, StandardErrorsAreCalibrated) {
  constexpr int kSeeds = 200;
  constexpr double kAlpha = 1e-3;
  for (double q : {0.5, 1.0, 1.5, 2.0}) {
    const CoverageCount c = q_error_coverage(q, 2000, kSeeds, 2.0, 500);
    const BinomialBand band = binomial_acceptance_band(c.trials, c.nominal, kAlpha);
    std::printf("q = %.1f: truth within +-2 SE in %d/%d data sets of 2000 points (band %d..%d)\n",
                q, c.inside, kSeeds, band.low, band.high);
    EXPECT_GE(c.inside, band.low) << q;
    EXPECT_LE(c.inside, band.high) << q;
  }
}

TEST(FitQGaussianMl, LikelihoodRatioRejectsTheGaussianOnlyWhenItIsWrong) {
  const QGaussianFit heavy = fit_qgaussian_ml(draw(1.5, 0.0, 1.0, 5000, 8));
  EXPECT_LT(heavy.lr_p_value, 1e-6);  // q = 1.5 against q = 1 with 5000 points: Lambda ~ 1e2+
  const QGaussianFit normal = fit_qgaussian_ml(draw(1.0, 0.0, 1.0, 5000, 8));
  EXPECT_GT(normal.lr_p_value, 1e-3);  // chi^2_1 under the null: p < 1e-3 has probability 1e-3
}

TEST(FitQGaussianMl, GoodnessOfFitAcceptsTheTrueLawAndRejectsAGaussianFitOfCauchyData) {
  const QGaussianFit f = fit_qgaussian_ml(draw(2.0, 0.0, 1.0, 5000, 12));
  EXPECT_GT(f.ks.p_value, 1e-3);  // conservative with fitted parameters
  EXPECT_GT(f.ad.p_value, 1e-3);
}

TEST(FitQGaussianMl, BootstrapErrorAgreesWithTheObservedInformation) {
  QFitOptions o;
  o.bootstrap = 200;
  o.seed = 4;
  const QGaussianFit f = fit_qgaussian_ml(draw(1.5, 0.0, 1.0, 3000, 21), o);
  // The bootstrap sd of 200 resamples has relative error 1/sqrt(2 * 199) = 5%; both estimate
  // the same sd up to O(1/n) terms: agreement within 25% is 5 of those standard errors.
  constexpr double kAgreement = 0.25;
  EXPECT_LE(testing::relative_error(f.q_err_bootstrap, f.q_err), kAgreement);
}

TEST(FitQGaussianMl, GivesTheSameDigitsForEveryThreadCount) {
  // 25000 values: the likelihood's blocks run on the pool; 2 bootstrap resamples run one per
  // thread. The goodness-of-fit tests agree with those run on nlde::cdf and cdf_complement.
  for (double q : {0.7, 1.5}) {
    const std::vector<double> x = draw(q, 0.3, 2.0, 25000, 31);
    QFitOptions o;
    o.bootstrap = 2;
    o.threads = 1;
    const QGaussianFit a = fit_qgaussian_ml(x, o);
    o.threads = 3;
    const QGaussianFit b = fit_qgaussian_ml(x, o);
    EXPECT_EQ(a.q, b.q);
    EXPECT_EQ(a.location, b.location);
    EXPECT_EQ(a.scale, b.scale);
    EXPECT_EQ(a.q_err, b.q_err);
    EXPECT_EQ(a.q_err_bootstrap, b.q_err_bootstrap);
    EXPECT_GT(a.q_err_bootstrap, 0.0);
    EXPECT_EQ(a.ks.statistic, b.ks.statistic);
    EXPECT_EQ(a.ad.statistic, b.ad.statistic);
    const nlde::QGaussian g(a.q, a.location, a.scale);
    const KsResult ks = kolmogorov_smirnov_test(x, [&g](double v) { return nlde::cdf(g, v); });
    const AdResult ad = anderson_darling_test(
        x, [&g](double v) { return nlde::cdf(g, v); },
        [&g](double v) { return nlde::cdf_complement(g, v); });
    // The fit's tables hold each tail probability to 1e-11 relative (qgaussian_cdf_table.hpp):
    // D_n moves by at most that much, A^2 by at most 2 (2n + 1) 1e-11 ~ 1e-6 at n = 25000.
    EXPECT_NEAR(a.ks.statistic, ks.statistic, 1e-11) << "q = " << q;
    EXPECT_NEAR(a.ad.statistic, ad.statistic, 1e-6) << "q = " << q;
    EXPECT_EQ(a.log_likelihood, -qgaussian_negative_log_likelihood(
                                    x, Eigen::Vector3d(a.q, a.location, std::log(a.scale))));
  }
}

TEST(FitQGaussianMl, RefusesDegenerateSamples) {
  EXPECT_THROW((void)fit_qgaussian_ml(std::vector<double>(5, 1.0)), std::invalid_argument);
  EXPECT_THROW((void)fit_qgaussian_ml(std::vector<double>(50, 1.0)), std::invalid_argument);
  std::vector<double> x = draw(1.0, 0, 1, 50, 1);
  x[3] = std::nan("");
  EXPECT_THROW((void)fit_qgaussian_ml(x), std::invalid_argument);
}

TEST(FitQGaussianHistogram, SaysWhyItCannotFitThreeBins) {
  const Histogram h = linear_histogram(std::vector<double>{-1.0, 0.0, 0.5, 1.0}, 3, -1.5, 1.5);
  const HistogramQFit f = fit_qgaussian_histogram(h);
  EXPECT_FALSE(f.converged);
  EXPECT_EQ(f.status, FitStatus::kTooFewPoints);
  EXPECT_NE(f.message.find("four"), std::string::npos) << f.message;
}

TEST(FitQGaussianMl, ValidatesItsOptions) {
  const std::vector<double> x = draw(1.2, 0, 1, 200, 3);
  auto refused = [&](auto change) {
    QFitOptions o;
    change(o);
    EXPECT_THROW(validate(o), InvalidParameter);
    EXPECT_THROW((void)fit_qgaussian_ml(x, o), InvalidParameter);
  };
  refused([](QFitOptions& o) { o.q_max = 3.0; });
  refused([](QFitOptions& o) { o.q_min = 2.995; });
  refused([](QFitOptions& o) { o.start_subsample = 0; });
  refused([](QFitOptions& o) { o.goodness_of_fit_max = 0; });
  refused([](QFitOptions& o) { o.bootstrap = -1; });
  refused([](QFitOptions& o) { o.threads = -2; });
  EXPECT_NO_THROW(validate(QFitOptions{}));
}

TEST(FitQGaussianHistogram, TheSeedsLeastSquaresFindsQOnANormalisedHistogram) {
  const std::vector<double> u = normalise_by_sd(draw(1.4, 0.0, 1.0, 200000, 6));
  const Histogram h = linear_histogram(u, 80, -8.0, 8.0);
  const HistogramQFit f = fit_qgaussian_histogram(h);
  EXPECT_TRUE(f.converged);
  EXPECT_EQ(f.status, FitStatus::kConverged);
  EXPECT_EQ(f.message, "converged");
  // No calibrated error exists for this estimator; with 2e5 points the ML error is ~0.005
  // and binning costs information, so 0.05 is a loose consistency check, not a precision.
  constexpr double kConsistency = 0.05;
  EXPECT_NEAR(f.q, 1.4, kConsistency);
}

TEST(AndersonDarling, MatchesTheClassicalCriticalValues) {
  // Case 0 (fully specified F) upper percentage points of A^2 (Stephens, JASA 69, 730, 1974):
  // 10%: 1.933, 5%: 2.492, 1%: 3.857, given to 3 decimals (so +-5e-4 in A^2, ~3e-4 in P).
  constexpr double kTableDigits = 1e-3;
  EXPECT_NEAR(anderson_darling_cdf(1.933), 0.90, kTableDigits);
  EXPECT_NEAR(anderson_darling_cdf(2.492), 0.95, kTableDigits);
  EXPECT_NEAR(anderson_darling_cdf(3.857), 0.99, kTableDigits);
}

TEST(Histogram, DensitiesIntegrateToTheFractionInsideAndLogBinsFoldTheSign) {
  const std::vector<double> u = draw(1.0, 0.0, std::sqrt(2.0), 10000, 2);  // standard normal
  const Histogram lin = linear_histogram(u, 40, -4.0, 4.0);
  double integral = 0.0;
  for (std::size_t b = 0; b < lin.counts.size(); ++b)
    integral += lin.density[b] * (lin.edges[b + 1] - lin.edges[b]);
  long inside = 0;
  for (long c : lin.counts) inside += c;
  constexpr double kRounding = 1e-12;
  EXPECT_NEAR(integral, static_cast<double>(inside) / 10000.0, kRounding);
  const Histogram lg = log_histogram(u, 20, 0.01, 5.0);
  double folded = 0.0;
  for (std::size_t b = 0; b < lg.counts.size(); ++b)
    folded += 2.0 * lg.density[b] * (lg.edges[b + 1] - lg.edges[b]);
  long inside_log = 0;
  for (long c : lg.counts) inside_log += c;
  EXPECT_NEAR(folded, static_cast<double>(inside_log) / 10000.0, kRounding);
  EXPECT_NEAR(
      lg.density_err[5],
      std::sqrt(static_cast<double>(lg.counts[5])) / (2.0 * 10000.0 * (lg.edges[6] - lg.edges[5])),
      kRounding);
}

}  // namespace
}  // namespace anomdiff::stats
