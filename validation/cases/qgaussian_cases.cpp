#include "validation/cases/qgaussian_cases.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "nlde/q_maps.hpp"
#include "nlde/qgaussian.hpp"
#include "validation/reference/boost_qgaussian.hpp"

namespace anomdiff::validation {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

double relative_error(double actual, double expected) {
  if (actual == expected) return 0.0;
  return std::abs(actual - expected) / std::abs(expected);
}

std::vector<double> q_values() {
  // Boost's distribution objects lose digits for |q - 1| < 1e-3 (huge shape parameters); the
  // unit tests cover that range against 50-digit arithmetic instead.
  std::vector<double> qs = q_grid();
  std::erase_if(qs, [](double q) { return std::abs(q - 1.0) < 1e-3 && q != 1.0; });
  return qs;
}

double integrate_pdf(const nlde::QGaussian& g) {
  gsl_set_error_handler_off();
  gsl_integration_workspace* workspace = gsl_integration_workspace_alloc(2000);
  gsl_function fn;
  fn.function = [](double x, void* params) {
    return nlde::pdf(*static_cast<const nlde::QGaussian*>(params), x);
  };
  fn.params = const_cast<nlde::QGaussian*>(&g);
  double value = 0.0, error = 0.0, total = 0.0;
  if (g.q() < 1.0) {
    const double end = nlde::support(g).second;
    for (double a = 0.0, b = 1.0; a < end; a = b, b *= 2.0) {
      gsl_integration_qags(&fn, a, std::min(b, end), 0.0, 1e-13, 2000, workspace, &value, &error);
      total += value;
    }
  } else {
    gsl_integration_qagiu(&fn, 0.0, 0.0, 1e-13, 2000, workspace, &value, &error);
    total = value;
  }
  gsl_integration_workspace_free(workspace);
  return 2.0 * total;
}

}  // namespace

std::vector<Check> qgaussian_verification() {
  double worst_pdf = 0.0, worst_cdf = 0.0, worst_quantile = 0.0, worst_mass = 0.0;
  for (double q : q_values()) {
    const nlde::QGaussian g(q);
    const BoostQGaussian ref{q, 1.0};
    const double half_width = q < 1.0 ? 1.0 / std::sqrt(1.0 - q) : 1e300;
    for (double u : {0.0, 0.3, 1.0, 2.0, 5.0}) {
      if (u >= 0.99 * half_width) continue;
      worst_pdf = std::max(worst_pdf, relative_error(nlde::pdf(g, -u), ref.pdf(-u)));
      if (u > 0.0) worst_cdf = std::max(worst_cdf, relative_error(nlde::cdf(g, -u), ref.cdf(-u)));
    }
    for (double p : {1e-6, 0.01, 0.3}) {
      const double x = nlde::quantile(g, p);
      // Boost's students_t cdf squares t and overflows past |t| ~ 1e154 (q near 3, p = 1e-6
      // gives |x| ~ 1e221); our own cdf has an asymptotic branch there, Boost has none.
      if (std::abs(x) > 1e150) continue;
      worst_quantile = std::max(worst_quantile, relative_error(ref.cdf(x), p));
    }
    if (q <= 2.5) worst_mass = std::max(worst_mass, std::abs(integrate_pdf(g) - 1.0));
  }
  const std::string section = "q-Gaussian family";
  return {
      relative_error_check(section, "pdf, q in [-3, 2.95]",
                           "Boost.Math students_t / beta / normal pdf", worst_pdf, 64 * kEps * 40,
                           "64 eps (1 + |log p|), |log p| < 40 here"),
      relative_error_check(section, "cdf lower tail, q in [-3, 2.95]",
                           "Boost.Math distributions' cdf", worst_cdf, 1000 * kEps,
                           "incomplete beta, Boost documents peak errors of a few hundred eps"),
      relative_error_check(section, "cdf(quantile(p)) = p, q in [-3, 2.95]",
                           "Boost.Math cdf of our quantile", worst_quantile, 1e5 * kEps,
                           "1000 eps times the cdf's condition |x f / F| < 100"),
      relative_error_check(section, "normalisation, q in [-3, 2.5]",
                           "GSL QAGS/QAGIU of the pdf (epsrel 1e-13)", worst_mass, 1e-12,
                           "GSL requested accuracy 1e-13, summed over panels"),
  };
}

Claim claim_gamma_four_thirds_gives_q_three_halves() {
  Claim claim;
  claim.id = 2;
  claim.claim =
      "gamma = 4/3 gives q = 3/2 (Sec. 4: <x^2> ~ t^(2/(3-q)) compared with <x^2> ~ t^(4/3))";
  const double q = nlde::q_from_msd_exponent(4.0 / 3.0);
  const double gamma_back = nlde::msd_exponent_from_q(1.5);
  char text[256];
  std::snprintf(text, sizeof text,
                "inverting gamma = 2/(3-q) at gamma = 4/3 gives q = %.17g; gamma(3/2) = %.17g", q,
                gamma_back);
  claim.result = text;
  const bool holds = std::abs(q - 1.5) <= 4 * kEps && std::abs(gamma_back - 4.0 / 3.0) <= 4 * kEps;
  claim.verdict = holds ? Verdict::kHolds : Verdict::kFails;
  claim.reason =
      "exact algebra, agreement to rounding (4 eps); the scaling gamma = 2/(3-q) itself is "
      "claim 1";
  return claim;
}

Claim claim_unit_variance_profile() {
  Claim claim;
  claim.id = 3;
  claim.claim = "the unit-variance q = 3/2 solution is (2/pi)/(1 + x^2)^2 (Eq. 14)";
  const nlde::QGaussian g = nlde::unit_variance_qgaussian(1.5);
  double worst = 0.0;
  for (double x = -50.0; x <= 50.0; x += 0.125) {
    const double expected = (2.0 / std::numbers::pi) / std::pow(1.0 + x * x, 2);
    worst = std::max(worst, relative_error(nlde::pdf(g, x), expected));
  }
  // Independently of our code: the variance of (2/pi)/(1+x^2)^2 by quadrature.
  gsl_set_error_handler_off();
  gsl_integration_workspace* workspace = gsl_integration_workspace_alloc(1000);
  gsl_function fn;
  fn.function = [](double x, void*) {
    return x * x * (2.0 / std::numbers::pi) / std::pow(1.0 + x * x, 2);
  };
  fn.params = nullptr;
  double half_variance = 0.0, error = 0.0;
  gsl_integration_qagiu(&fn, 0.0, 0.0, 1e-12, 1000, workspace, &half_variance, &error);
  gsl_integration_workspace_free(workspace);
  const double variance = 2.0 * half_variance;
  char text[256];
  std::snprintf(text, sizeof text,
                "max relative deviation of our unit-variance q = 3/2 pdf from Eq. 14 over "
                "|x| <= 50: %.2e; variance of Eq. 14 by quadrature: %.12f",
                worst, variance);
  claim.result = text;
  const bool holds = worst <= 1e-13 && std::abs(variance - 1.0) <= 1e-9;
  claim.verdict = holds ? Verdict::kHolds : Verdict::kFails;
  claim.reason =
      "pdf agreement to rounding (bound 1e-13 = 16 eps (1 + |log p|)) and Eq. 14 has unit "
      "variance (quadrature, bound 1e-9: the x^-2 tail limits QAGIU)";
  return claim;
}

}  // namespace anomdiff::validation
