// Continuity across q = 1 with no loss of accuracy: at q = 1 +- 1e-9 and 1 +- 1e-4 the pdf,
// cdf and quantile agree with the same closed forms evaluated in 50-digit arithmetic
// (boost::multiprecision::cpp_bin_float_50), where no cancellation can hide.
#include <gtest/gtest.h>

#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/erf.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <cstdio>

#include "nlde/qgaussian.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::nlde {
namespace {

using Real = boost::multiprecision::cpp_bin_float_50;
using testing::kEps;
using testing::relative_error;

// C_q from its Gamma-function definition, in 50 digits.
Real normalisation_50(const Real& q) {
  const Real pi = boost::math::constants::pi<Real>();
  // Gamma(1e9) overflows even 50-digit floats: the quotients go through lgamma, whose absolute
  // error (~1e-50 x 2e10) is far below double precision.
  using boost::math::lgamma;
  if (q < 1) {
    return 2 * sqrt(pi) * exp(lgamma(1 / (1 - q)) - lgamma((3 - q) / (2 * (1 - q)))) /
           ((3 - q) * sqrt(1 - q));
  }
  return sqrt(pi) * exp(lgamma((3 - q) / (2 * (q - 1))) - lgamma(1 / (q - 1))) / sqrt(q - 1);
}

double pdf_50(double q_in, double u_in) {
  const Real q = q_in;
  const Real u = u_in;
  return static_cast<double>(pow(1 - (1 - q) * u * u, 1 / (1 - q)) / normalisation_50(q));
}

// The lower tail P(U <= u), u <= 0, by the incomplete beta function in 50 digits.
double lower_cdf_50(double q_in, double u_in) {
  const Real q = q_in;
  const Real u = u_in;
  if (q > 1) {
    const Real n = (3 - q) / (q - 1);
    const Real t2 = u * u * (3 - q);
    return static_cast<double>(boost::math::ibeta(n / 2, Real(0.5), n / (n + t2)) / 2);
  }
  const Real a = (2 - q) / (1 - q);
  return static_cast<double>(boost::math::ibeta(a, a, (1 + u * sqrt(1 - q)) / 2));
}

TEST(QGaussianNearOne, PdfKeepsFullAccuracy) {
  // exp(y) with |y| <= 20 here: 64 eps (1 + |y|) covers the double evaluation.
  for (double dq : {1e-9, -1e-9, 1e-4, -1e-4}) {
    const double q = 1.0 + dq;
    const QGaussian g(q);
    double worst = 0.0;
    for (double u : {0.0, 0.3, 1.0, 2.0, 4.0}) {
      const double expected = pdf_50(q, u);
      const double rel = relative_error(pdf(g, u), expected);
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 64 * kEps * (1.0 + std::abs(std::log(expected))))
          << "q = " << q << " u = " << u;
    }
    std::printf("[worst] pdf at q = 1 %+g vs 50 digits: %.3e\n", dq, worst);
  }
}

TEST(QGaussianNearOne, NormalisationKeepsFullAccuracy) {
  for (double dq : {1e-9, -1e-9, 1e-4, -1e-4}) {
    const double q = 1.0 + dq;
    EXPECT_LE(relative_error(normalisation(q), static_cast<double>(normalisation_50(q))),
              16 * kEps)  // tgamma_delta_ratio is accurate to a few eps (Boost docs)
        << "q = " << q;
  }
}

TEST(QGaussianNearOne, CdfAndQuantileKeepFullAccuracy) {
  // Same bound as the grid test against Boost (1000 eps): the multiprecision reference has
  // no error at this level.
  for (double dq : {1e-9, -1e-9, 1e-4, -1e-4}) {
    const double q = 1.0 + dq;
    const QGaussian g(q);
    double worst = 0.0;
    for (double u : {-0.1, -1.0, -2.5, -5.0}) {
      const double expected = lower_cdf_50(q, u);
      const double rel = relative_error(cdf(g, u), expected);
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 1000 * kEps) << "q = " << q << " u = " << u;
      // quantile(cdf(u)) = u, with the condition number |F/(u f)| <= 30 for these u.
      EXPECT_LE(relative_error(quantile(g, expected), u), 3e4 * kEps) << "q = " << q;
    }
    std::printf("[worst] cdf at q = 1 %+g vs 50 digits: %.3e\n", dq, worst);
  }
}

TEST(QGaussianNearOne, ApproachesTheGaussianAtTheRightRate) {
  // pdf_q(u)/pdf_1(u) = 1 + (q-1) (u^4/2 - c) + O((q-1)^2) with a u-independent c: the
  // differences between two abscissae scale linearly in (q - 1), so no jump at q = 1.
  const QGaussian gauss(1.0);
  for (double dq : {1e-9, -1e-9, 1e-4, -1e-4}) {
    const QGaussian g(1.0 + dq);
    const double r0 = pdf(g, 0.0) / pdf(gauss, 0.0);
    const double r2 = pdf(g, 2.0) / pdf(gauss, 2.0);
    const double expected = dq * (16.0 / 2.0);  // (u^4/2 at u = 2) - (u^4/2 at u = 0)
    EXPECT_NEAR((r2 - r0), expected, 1e-3 * std::abs(expected) + 64 * kEps) << dq;
  }
}

}  // namespace
}  // namespace anomdiff::nlde
