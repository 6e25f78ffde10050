// The q-Gaussian family against Boost.Math's students_t, beta and normal distributions over
// the q grid [-3, 2.95], and its special members and error handling.
#include "nlde/qgaussian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "tests/testing/near.hpp"
#include "validation/reference/boost_qgaussian.hpp"

namespace anomdiff::nlde {
namespace {

using testing::kEps;
using testing::relative_error;
using validation::BoostQGaussian;
using validation::q_grid;

// Standardised abscissae u = x/s, kept inside the support for q < 1 (|u| < 1/sqrt(1-q)).
std::vector<double> abscissae(double q) {
  std::vector<double> u = {0.0, 0.1, 0.5, 1.0, 1.7, 3.0, 6.0, 20.0};
  if (q < 1.0) {
    const double half_width = 1.0 / std::sqrt(1.0 - q);
    std::erase_if(u, [&](double v) { return v >= 0.999 * half_width; });
    for (double f : {0.3, 0.9, 0.99}) u.push_back(f * half_width);
  }
  std::vector<double> both;
  for (double v : u) {
    both.push_back(v);
    both.push_back(-v);
  }
  return both;
}

// Worst errors over the grid, printed so that the closing note can quote them.
struct Worst {
  const char* what;
  double rel = 0.0;
  double at_q = 0.0;
  double at_x = 0.0;
  void update(double r, double q, double x) {
    if (r > rel) {
      rel = r;
      at_q = q;
      at_x = x;
    }
  }
  ~Worst() { std::printf("[worst] %-22s %.3e (q = %.10g, x = %.6g)\n", what, rel, at_q, at_x); }
};

TEST(QGaussianPdf, MatchesBoostDistributionsOverTheQGrid) {
  // Our pdf is exp(y) with y = log1p(-(1-q)u^2)/(1-q) - log(C_q s): a few roundings in y,
  // amplified by |y| in exp; Boost's reference carries comparable rounding (its own pow/exp
  // and Gamma ratio, documented at a few tens of eps). Bound: 64 eps (1 + |y|).
  Worst worst{"pdf vs Boost"};
  for (double q : q_grid()) {
    if (std::abs(q - 1.0) < 1e-3)
      continue;  // see QGaussianNearOne: Boost's beta and
                 // students_t lose digits for huge parameters
    for (double s : {1.0, 0.37}) {
      const QGaussian g(q, 0.0, s);
      const BoostQGaussian ref{q, s};
      for (double u : abscissae(q)) {
        const double x = u * s;
        const double expected = ref.pdf(x);
        const double tol = 64 * kEps * (1.0 + std::abs(std::log(expected)));
        const double rel = relative_error(pdf(g, x), expected);
        worst.update(rel, q, x);
        EXPECT_LE(rel, tol) << "q = " << q << ", s = " << s << ", x = " << x;
      }
    }
  }
}

TEST(QGaussianPdf, HonoursTheLocation) {
  const QGaussian shifted(1.3, 2.5, 0.7);
  const QGaussian centred(1.3, 0.0, 0.7);
  // (2.5 + 0.4) - 2.5 rounds to 0.4 within an ulp: the values agree to a few ulps.
  EXPECT_DOUBLE_EQ(pdf(shifted, 2.5 + 0.4), pdf(centred, 0.4));
  EXPECT_DOUBLE_EQ(cdf(shifted, 2.5 - 1.1), cdf(centred, -1.1));
}

TEST(QGaussianCdf, MatchesBoostDistributionsOverTheQGrid) {
  // Both sides evaluate a regularised incomplete beta (Boost documents peak errors of a few
  // hundred eps for ibeta on its test data): bound 1000 eps relative on the lower tail, where
  // the value is smallest; by symmetry the upper tail is its complement.
  constexpr double kTol = 1000 * kEps;
  Worst worst{"cdf vs Boost"};
  for (double q : q_grid()) {
    if (std::abs(q - 1.0) < 1e-3) continue;  // covered against 50 digits (QGaussianNearOne)
    const QGaussian g(q);
    const BoostQGaussian ref{q, 1.0};
    for (double x : abscissae(q)) {
      if (x > 0.0) continue;
      const double rel = relative_error(cdf(g, x), ref.cdf(x));
      worst.update(rel, q, x);
      EXPECT_LE(rel, kTol) << "q = " << q << ", x = " << x;
      EXPECT_LE(relative_error(cdf_complement(g, -x), ref.cdf(x)), kTol) << q << " " << x;
    }
  }
}

TEST(QGaussianQuantile, MatchesBoostAndInvertsTheCdf) {
  // The quantile inverts an incomplete beta by Boost's ibeta_inv (Newton/Halley to full
  // precision); its relative condition is |F/(x f)|, which stays below ~100 for the p used
  // here, so 1000 eps x 100 bounds both sides' rounding.
  constexpr double kTol = 1e5 * kEps;
  Worst worst{"quantile vs Boost"};
  for (double q : q_grid()) {
    if (std::abs(q - 1.0) < 1e-3) continue;  // covered against 50 digits (QGaussianNearOne)
    const QGaussian g(q);
    const BoostQGaussian ref{q, 1.0};
    for (double p : {1e-10, 1e-4, 0.01, 0.2, 0.45, 0.5, 0.7, 0.99}) {
      const double x = quantile(g, p);
      if (p == 0.5) {
        EXPECT_EQ(x, 0.0) << "q = " << q;  // exact by symmetry
        continue;
      }
      double expected = 0.0;
      try {
        expected = ref.quantile(p);
      } catch (const std::overflow_error&) {
        // q close to 3 and p <= 1e-10: |x| ~ p^(-1/n) with n ~ 0.05 passes 1e300 and overflows.
        EXPECT_TRUE(std::isinf(x) || std::abs(x) > 1e300) << "q = " << q << ", p = " << p;
        continue;
      }
      const double rel = relative_error(x, expected);
      worst.update(rel, q, p);
      EXPECT_LE(rel, kTol) << "q = " << q << ", p = " << p;
      // cdf(quantile(p)) = p up to the rounding of x (eps |x|) times the cdf's relative
      // condition |x f(x)/F(x)|, which is large near the compact support's edge (q < 1).
      const double tail = p <= 0.5 ? p : 1.0 - p;
      const double condition = std::abs(x * pdf(g, x) / tail);
      EXPECT_LE(relative_error(p <= 0.5 ? cdf(g, x) : cdf_complement(g, x), tail),
                1000 * kEps * (1.0 + condition))
          << "round trip, q = " << q << ", p = " << p;
    }
  }
}

TEST(QGaussianQuantile, ReturnsTheSupportAtZeroAndOne) {
  const QGaussian compact(0.5, 1.0, 2.0);
  const auto [lower, upper] = support(compact);
  EXPECT_DOUBLE_EQ(lower, 1.0 - 2.0 / std::sqrt(0.5));
  EXPECT_EQ(quantile(compact, 0.0), lower);
  EXPECT_EQ(quantile(compact, 1.0), upper);
  EXPECT_EQ(quantile(QGaussian(1.5), 1.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(pdf(compact, upper + 1e-9), 0.0);
  EXPECT_EQ(cdf(compact, upper + 1e-9), 1.0);
}

TEST(QGaussianUnitVariance, IsTheSeedPapersProfileAtQThreeHalves) {
  // Seed paper Eq. (14): p(x) = (2/pi)/(1 + x^2)^2. Both sides are a handful of roundings
  // (plus exp/log amplification by |log p| <= 12 over this range): 16 eps (1 + |log p|).
  const QGaussian g = unit_variance_qgaussian(1.5);
  for (double x = -30.0; x <= 30.0; x += 0.25) {
    const double expected = (2.0 / std::numbers::pi) / std::pow(1.0 + x * x, 2);
    EXPECT_LE(relative_error(pdf(g, x), expected), 16 * kEps * (1.0 + std::abs(std::log(expected))))
        << "x = " << x;
  }
  const Variance v = variance(g);
  ASSERT_TRUE(v.is_finite());
  EXPECT_NEAR(v.value(), 1.0, 4 * kEps);
}

TEST(QGaussianVariance, IsInfiniteInATypedWayFromFiveThirds) {
  for (double q : {5.0 / 3.0, 2.0, 2.95}) {
    const Variance v = variance(QGaussian(q));
    EXPECT_FALSE(v.is_finite()) << q;
    EXPECT_EQ(v.value(), std::numeric_limits<double>::infinity()) << q;
  }
  EXPECT_THROW((void)unit_variance_qgaussian(5.0 / 3.0), InvalidParameter);
  const Variance gauss = variance(QGaussian(1.0, 0.0, 2.0));
  EXPECT_TRUE(gauss.is_finite());
  EXPECT_EQ(gauss.value(), 2.0);  // s^2/2
}

TEST(QGaussianParameters, InvalidOnesThrowNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    double q, location, scale;
    const char* name;
  };
  for (const Case& c :
       {Case{3.0, 0.0, 1.0, "q"}, Case{3.5, 0.0, 1.0, "q"}, Case{nan, 0.0, 1.0, "q"},
        Case{1.2, 0.0, 0.0, "scale"}, Case{1.2, 0.0, -1.0, "scale"},
        Case{1.2, nan, 1.0, "location"}, Case{1.2, 0.0, nan, "scale"}}) {
    try {
      (void)QGaussian(c.q, c.location, c.scale);
      ADD_FAILURE() << "no throw for " << c.name;
    } catch (const InvalidParameter& e) {
      EXPECT_EQ(e.name(), c.name);
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)quantile(QGaussian(1.0), 1.5), InvalidParameter);
  EXPECT_THROW((void)pdf(QGaussian(1.0), nan), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::nlde
