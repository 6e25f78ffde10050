// The exact source solution (nlde/barenblatt.hpp), checked without any PDE solver: the PDE
// residual in 50-digit arithmetic, mass and second moment by GSL quadrature, cell averages and
// tail masses against quadrature, and the seed paper's printed form (docs/nlde_exact_solution.md).
#include "nlde/barenblatt.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "core/errors.hpp"
#include "tests/nlde/barenblatt_reference.hpp"
#include "tests/testing/near.hpp"

namespace anomdiff::nlde {
namespace {

using reference::Real;
using testing::relative_error;

// nu across the regimes: porous medium (3, 2, 1.5), heat (1), fast diffusion (0.8, 0.5, 0.4).
const std::vector<double> kNus = {3.0, 2.0, 1.5, 1.0, 0.8, 0.5, 0.4};
constexpr double kD = 0.7;     // a non-unit D, so that a misplaced D cannot cancel
constexpr double kMass = 2.3;  // a non-unit mass, same reason
constexpr double kT = 1.7;

// Positions inside the support (nu > 1) or the bulk (nu <= 1), as fractions of a width.
const std::vector<double> kFractions = {0.0, 0.1, 0.5, 0.9};

double width_for_points(const Barenblatt& b, double t) {
  return std::min(front(b, t), 3.0 * scale(b, t));
}

TEST(Barenblatt, DerivedSolutionSolvesThePdeToFiftyDigitPrecision) {
  // Residual floor from the difference steps in reference::relative_residual (~1e-20).
  constexpr double kResidualTolerance = 1e-16;
  for (double nu : kNus) {
    const Barenblatt b(nu, kD, kMass);
    const auto p = reference::derived_solution(Real(2) - nu, Real(kD), Real(kMass));
    for (double f : kFractions) {
      const double x = f * width_for_points(b, kT);
      const double res = static_cast<double>(reference::relative_residual(p, Real(kD), x, kT));
      EXPECT_LT(res, kResidualTolerance) << "nu = " << nu << ", x = " << x;
    }
  }
}

TEST(Barenblatt, LibraryDensityMatchesTheMultiprecisionFormula) {
  // double evaluation of pow/exp/log1p chains with a condition number ~ 1/|1-q| ~ 10-100.
  constexpr double kTolerance = 1e-13;
  for (double nu : kNus) {
    const Barenblatt b(nu, kD, kMass);
    const auto p = reference::derived_solution(Real(2) - nu, Real(kD), Real(kMass));
    for (double f : kFractions) {
      const double x = f * width_for_points(b, kT);
      const double expected = static_cast<double>(p(Real(x), Real(kT)));
      EXPECT_LT(relative_error(density(b, x, kT), expected), kTolerance) << "nu = " << nu;
    }
  }
}

TEST(Barenblatt, HeatKernelAtNuOne) {
  constexpr double kTolerance = 4 * testing::kEps;  // a few roundings in exp and sqrt
  const Barenblatt b(1.0, kD, kMass);
  const double x = 0.9;
  const double expected = kMass * std::exp(-x * x / (4 * kD * kT)) / std::sqrt(4 * M_PI * kD * kT);
  EXPECT_LT(relative_error(density(b, x, kT), expected), kTolerance);
  EXPECT_LT(relative_error(second_moment(b, kT), kMass * 2 * kD * kT), kTolerance);
}

// The seed's Eq. (nlde2) with the normalising A_q = 1/C_q does not solve the equation as
// written; it solves it with D replaced by D_eff = D (3-q)^((1-q)/2) C_q^(1-q) / (2(2-q)).
TEST(Barenblatt, SeedPrintedFormSolvesOnlyARescaledEquation) {
  constexpr double kResidualTolerance = 1e-16;   // as in the derived-solution test
  constexpr double kMinimumSeedResidual = 1e-2;  // an O(1) mismatch, far above the floor
  for (double nu : kNus) {
    const Real q = Real(2) - nu;
    const Real c = reference::normalisation_mp(q);
    const auto seed = reference::seed_printed(q, Real(kD), 1 / c);
    const Real d_eff = Real(kD) * pow(3 - q, (1 - q) / 2) * pow(c, 1 - q) / (2 * (2 - q));
    const Barenblatt b(nu, kD, 1.0);
    const double x = 0.5 * width_for_points(b, kT);
    const double as_written =
        static_cast<double>(reference::relative_residual(seed, Real(kD), x, kT));
    const double rescaled = static_cast<double>(reference::relative_residual(seed, d_eff, x, kT));
    EXPECT_GT(as_written, kMinimumSeedResidual) << "nu = " << nu;
    EXPECT_LT(rescaled, kResidualTolerance) << "nu = " << nu;
  }
  // At q = 1 the printed form is the Gaussian of variance D t: the heat kernel of D/2.
  const Real c1 = reference::normalisation_mp(Real(1));
  const auto seed1 = reference::seed_printed(Real(1), Real(kD), 1 / c1);
  EXPECT_LT(static_cast<double>(reference::relative_residual(seed1, Real(kD) / 2, 0.3, kT)),
            kResidualTolerance);
}

// For q != 1 the printed scale is right for exactly one amplitude (mass): the nonlinear
// equation ties the two. A_q* = sqrt(3-q) (2(2-q))^(1/(q-1)) makes the printed form exact.
TEST(Barenblatt, SeedPrintedFormIsExactForOneSpecialAmplitude) {
  constexpr double kResidualTolerance = 1e-16;  // as in the derived-solution test
  for (double nu : kNus) {
    if (nu == 1.0) continue;  // linear: no amplitude can fix the factor 2 (previous test)
    const Real q = Real(2) - nu;
    const Real a_star = sqrt(3 - q) * pow(2 * (2 - q), 1 / (q - 1));
    const auto seed = reference::seed_printed(q, Real(kD), a_star);
    const Barenblatt b(nu, kD, 1.0);
    const double x = 0.5 * width_for_points(b, kT);
    EXPECT_LT(static_cast<double>(reference::relative_residual(seed, Real(kD), x, kT)),
              kResidualTolerance)
        << "nu = " << nu;
  }
}

struct Quadrature {
  double value = 0.0;
  int status = GSL_SUCCESS;
};

// Integral of f over [lo, hi] (hi may be +infinity) by GSL QAGS / QAGIU.
Quadrature integrate(const std::function<double(double)>& f, double lo, double hi) {
  gsl_set_error_handler_off();
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(4000);
  gsl_function fn;
  fn.function = [](double x, void* params) {
    return (*static_cast<const std::function<double(double)>*>(params))(x);
  };
  fn.params = const_cast<std::function<double(double)>*>(&f);
  constexpr double kEpsRel = 1e-12;
  Quadrature r;
  double error = 0.0;
  r.status = std::isinf(hi)
                 ? gsl_integration_qagiu(&fn, lo, 0.0, kEpsRel, 4000, w, &r.value, &error)
                 : gsl_integration_qags(&fn, lo, hi, 0.0, kEpsRel, 4000, w, &r.value, &error);
  gsl_integration_workspace_free(w);
  return r;
}

// The half-line integral in geometric panels from the peak, each finite (the heavy tails of
// nu < 1 end with one QAGIU panel).
double half_line_integral(const Barenblatt& b, const std::function<double(double)>& f) {
  const double sigma = scale(b, kT);
  const double end = front(b, kT);
  double total = 0.0;
  double a = 0.0;
  for (double c = sigma; a < std::min(end, 64 * sigma); a = c, c *= 2.0) {
    const Quadrature q = integrate(f, a, std::min(c, end));
    EXPECT_EQ(q.status, GSL_SUCCESS);
    total += q.value;
  }
  if (std::isinf(end)) {
    const Quadrature q = integrate(f, a, end);
    EXPECT_EQ(q.status, GSL_SUCCESS);
    total += q.value;
  }
  return total;
}

TEST(Barenblatt, MassAndSecondMomentByQuadrature) {
  constexpr double kTolerance = 1e-10;  // GSL requested 1e-12 per panel; ~10 panels
  for (double nu : kNus) {
    const Barenblatt b(nu, kD, kMass);
    const double mass = 2 * half_line_integral(b, [&](double x) { return density(b, x, kT); });
    EXPECT_LT(relative_error(mass, kMass), kTolerance) << "nu = " << nu;
    if (nu > 1.0 / 3.0) {
      const double m2 =
          2 * half_line_integral(b, [&](double x) { return x * x * density(b, x, kT); });
      EXPECT_LT(relative_error(m2, second_moment(b, kT)), kTolerance) << "nu = " << nu;
    }
  }
}

TEST(Barenblatt, CellAveragesAndTailMassAgreeWithQuadrature) {
  constexpr double kTolerance = 1e-10;  // GSL requested 1e-12; cdf differences lose <1e-14
  for (double nu : kNus) {
    const Barenblatt b(nu, kD, kMass);
    const double sigma = scale(b, kT);
    const double far = std::isinf(front(b, kT)) ? 40 * sigma : 0.99 * front(b, kT);
    for (auto [lo, hi] : std::vector<std::pair<double, double>>{
             {-0.3 * sigma, 0.2 * sigma}, {0.5 * sigma, 0.6 * sigma}, {-far, -0.9 * far}}) {
      const Quadrature q = integrate([&](double x) { return density(b, x, kT); }, lo, hi);
      ASSERT_EQ(q.status, GSL_SUCCESS);
      EXPECT_LT(relative_error(cell_average(b, lo, hi, kT), q.value / (hi - lo)), kTolerance)
          << "nu = " << nu << " [" << lo << ", " << hi << "]";
    }
    const double L = 0.5 * far;
    const double tail = 2 * (half_line_integral(b, [&](double x) { return density(b, x, kT); }) -
                             integrate([&](double x) { return density(b, x, kT); }, 0, L).value);
    // The difference of two O(M) integrals: absolute accuracy 1e-12 M.
    EXPECT_NEAR(tail_mass(b, L, kT), tail, 1e-11 * kMass) << "nu = " << nu;
  }
}

TEST(Barenblatt, FrontAndTailHalfWidth) {
  // Bisection stops at 1e-13 relative width in L; d(ln tail)/d(ln L) = -3 makes that 3e-13 in
  // the mass, plus the cdf_complement's own error (~1e-14 relative): 1e-11 leaves a margin.
  constexpr double kTailTolerance = 1e-11;
  const Barenblatt porous(2.0, kD, kMass);
  const double xf = front(porous, kT);
  EXPECT_EQ(density(porous, xf, kT), 0.0);
  EXPECT_GT(density(porous, 0.999 * xf, kT), 0.0);
  EXPECT_EQ(tail_mass(porous, xf, kT), 0.0);
  EXPECT_TRUE(std::isinf(front(Barenblatt(0.5), kT)));
  const Barenblatt fast(0.5, kD, kMass);
  for (double fraction : {1e-3, 1e-8, 1e-14}) {
    const double L = half_width_for_tail_mass(fast, fraction, kT);
    EXPECT_LT(relative_error(tail_mass(fast, L, kT), fraction * kMass), kTailTolerance) << fraction;
  }
}

TEST(Barenblatt, TruncatedSecondMomentConvergesToTheFullOne) {
  constexpr double kTolerance = 1e-12;  // Gauss-Kronrod panels at 1e-15 each
  const Barenblatt heat(1.0, kD, kMass);
  EXPECT_LT(relative_error(truncated_second_moment(heat, 50 * scale(heat, kT), kT),
                           second_moment(heat, kT)),
            kTolerance);
  const Barenblatt porous(3.0, kD, kMass);
  EXPECT_LT(relative_error(truncated_second_moment(porous, 1e3, kT), second_moment(porous, kT)),
            kTolerance);
  // Fast diffusion: the bias of a finite domain decays only like L^(3 - 2/(q-1)).
  const Barenblatt fast(0.5, kD, kMass);  // q = 1.5: x^2 p ~ x^-2, bias ~ 1/L
  const double sigma = scale(fast, kT);
  const double bias10 = 1 - truncated_second_moment(fast, 10 * sigma, kT) / second_moment(fast, kT);
  const double bias100 =
      1 - truncated_second_moment(fast, 100 * sigma, kT) / second_moment(fast, kT);
  EXPECT_GT(bias10, 0.0);
  EXPECT_NEAR(bias10 / bias100, 10.0, 0.5);  // ~1/L asymptotically; 5% from the next term
}

TEST(Barenblatt, TimeForVarianceInvertsTheSecondMoment) {
  constexpr double kTolerance = 1e-13;  // pow round trip
  for (double nu : {3.0, 1.0, 0.5}) {
    const Barenblatt b(nu, kD, kMass);
    const double t = time_for_variance(b, 2.5);
    EXPECT_LT(relative_error(second_moment(b, t) / kMass, 2.5), kTolerance);
  }
}

TEST(Barenblatt, RejectsBadParameters) {
  EXPECT_THROW(Barenblatt(0.0), InvalidParameter);
  EXPECT_THROW(Barenblatt(-1.0), InvalidParameter);
  EXPECT_THROW(Barenblatt(1.0, 0.0), InvalidParameter);
  EXPECT_THROW(Barenblatt(1.0, 1.0, -2.0), InvalidParameter);
  EXPECT_THROW(Barenblatt(NAN), InvalidParameter);
  EXPECT_THROW((void)density(Barenblatt(1.0), 0.0, 0.0), InvalidParameter);
  EXPECT_THROW((void)second_moment(Barenblatt(0.3), 1.0), InvalidParameter);
  EXPECT_THROW((void)cell_average(Barenblatt(1.0), 1.0, 1.0, 1.0), InvalidParameter);
}

}  // namespace
}  // namespace anomdiff::nlde
