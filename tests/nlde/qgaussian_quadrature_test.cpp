// Normalisation and variance of the q-Gaussian family by GSL adaptive quadrature: a reference
// independent of the Gamma-function closed forms.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "nlde/qgaussian.hpp"
#include "validation/reference/boost_qgaussian.hpp"

namespace anomdiff::nlde {
namespace {

struct Quadrature {
  double value = 0.0;
  double error_estimate = 0.0;
  int status = GSL_SUCCESS;
};

// Integral of f over the support of g: QAGS on the compact support (q < 1), QAGIU on the
// infinite one (QAGIU maps [0, inf) to (0, 1] and extrapolates the
// algebraic end-point behaviour of the heavy tails).
Quadrature integrate_over_support(const QGaussian& g, const std::function<double(double)>& f) {
  gsl_set_error_handler_off();
  gsl_integration_workspace* workspace = gsl_integration_workspace_alloc(2000);
  gsl_function fn;
  fn.function = [](double x, void* params) {
    return (*static_cast<const std::function<double(double)>*>(params))(x);
  };
  fn.params = const_cast<std::function<double(double)>*>(&f);
  Quadrature result;
  constexpr double kEpsRel = 1e-13;
  // Both integrate the half line [0, end) from the peak (the integrands are even) and double:
  // starting at the peak lets the adaptive bisection find it even when the compact support is
  // 3e4 scales wide (q = 1 - 1e-9), where a symmetric interval would sample only the flat tails.
  if (g.q() < 1.0) {
    // Geometric panels [0, 1], [1, 2], [2, 4], ... up to the support's end, for the same reason.
    const double end = support(g).second;
    for (double a = 0.0, b = 1.0; a < end; a = b, b *= 2.0) {
      double value = 0.0, error = 0.0;
      const int status = gsl_integration_qags(&fn, a, std::min(b, end), 0.0, kEpsRel, 2000,
                                              workspace, &value, &error);
      if (status != GSL_SUCCESS) result.status = status;
      result.value += value;
      result.error_estimate += error;
    }
  } else {
    result.status = gsl_integration_qagiu(&fn, 0.0, 0.0, kEpsRel, 2000, workspace, &result.value,
                                          &result.error_estimate);
  }
  result.value *= 2.0;
  result.error_estimate *= 2.0;
  gsl_integration_workspace_free(workspace);
  return result;
}

TEST(QGaussianQuadrature, NormalisationIsOneOverTheQGrid) {
  // The tolerance is GSL's own error estimate (at most a few times the requested 1e-13 where
  // the integrand is smooth), floored at 1e-12 for the accumulation of ~1000 panel sums.
  double worst = 0.0;
  for (double q : validation::q_grid()) {
    const QGaussian g(q, 0.0, 1.0);
    const Quadrature mass = integrate_over_support(g, [&](double x) { return pdf(g, x); });
    if (q > 2.5) {
      // For q > 2.5 the tail ~ x^(-2/(q-1)) decays slower than x^(-1.34): QAGIU's
      // extrapolation reports failure or a large error estimate; the check is its estimate.
      EXPECT_LE(std::abs(mass.value - 1.0), std::max(10 * mass.error_estimate, 1e-12)) << q;
      continue;
    }
    ASSERT_EQ(mass.status, GSL_SUCCESS) << "q = " << q << ": " << gsl_strerror(mass.status);
    const double tol = std::max(2 * mass.error_estimate, 1e-12);
    worst = std::max(worst, std::abs(mass.value - 1.0));
    EXPECT_LE(std::abs(mass.value - 1.0), tol) << "q = " << q;
  }
  std::printf("[worst] normalisation vs GSL |int pdf - 1| = %.3e (q <= 2.5)\n", worst);
}

TEST(QGaussianQuadrature, VarianceMatchesTheClosedFormBelowFiveThirds) {
  // x^2 pdf decays like x^(2 - 2/(q-1)); up to q = 1.5 (x^-2) QAGIU converges to 1e-13, above
  // it the slowly decaying tail limits the quadrature: we use GSL's error estimate there too.
  double worst = 0.0;
  for (double q : validation::q_grid()) {
    if (q >= 5.0 / 3.0 - 1e-12) continue;
    const QGaussian g(q, 0.0, 1.3);
    const Quadrature second =
        integrate_over_support(g, [&](double x) { return x * x * pdf(g, x); });
    const double expected = variance(g).value();
    const double rel = std::abs(second.value - expected) / expected;
    if (q <= 1.5 + 1e-12) {
      ASSERT_EQ(second.status, GSL_SUCCESS) << "q = " << q;
      worst = std::max(worst, rel);
      EXPECT_LE(rel, std::max(2 * second.error_estimate / expected, 1e-11)) << "q = " << q;
    } else {
      EXPECT_LE(rel, std::max(10 * second.error_estimate / expected, 1e-11)) << "q = " << q;
    }
  }
  std::printf("[worst] variance vs GSL relative = %.3e (q <= 1.5)\n", worst);
}

}  // namespace
}  // namespace anomdiff::nlde
