#include "nlde/qgaussian.hpp"

#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/erf.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/errors.hpp"
#include "nlde/q_maps.hpp"

namespace anomdiff::nlde {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Below this, 1 - r of the quantile's incomplete-beta inversion has lost its digits to
// underflow and the leading term of the x -> 0 expansion is exact to double precision.
constexpr double kTinyTailArgument = 1e-250;

void validate_q(const char* where, double q) {
  require_finite(where, "q", q);
  if (!(q < 3.0)) throw InvalidParameter(where, "q", q, "must be < 3");
}

// Gamma(a)/Gamma(a + 1/2), accurate for large a (Boost's tgamma_delta_ratio).
double gamma_half_ratio(double a) { return boost::math::tgamma_delta_ratio(a, 0.5); }

double standardised(const QGaussian& g, double x) { return (x - g.location()) / g.scale(); }

// Both branches of the family reduce to one incomplete-beta tail (docs/qgaussian.md):
//   1 < q < 3: P(U < -|u|) = 1/2 I_{1-r}(A, 1/2), A = n/2, r = t^2/(n + t^2), t = sqrt(3-q) u;
//   q < 1:     P(U < -|u|) = 1/2 I_{1-r}(A, 1/2), A = (2-q)/(1-q), r = w^2, w = sqrt(1-q) u,
// the second from I_y(a, a) = 1/2 I_{4y(1-y)}(a, 1/2) for y <= 1/2 with 4y(1-y) = 1 - w^2.
// For r < 1/2 we evaluate the complement I_r(1/2, A), whose argument does not round to 1;
// this keeps full accuracy as A -> infinity (q -> 1), where ibeta(A, A, y) does not.
struct TailArgument {
  double shape;         // A
  double r;             // the argument of I_r(1/2, A)
  double r_complement;  // 1 - r, computed without cancellation
};

TailArgument tail_argument(double q, double u) {
  if (q > 1.0) {
    const double n = student_t_dof_from_q(q);
    const double t2 = (3.0 - q) * u * u;
    return {0.5 * n, t2 / (n + t2), n / (n + t2)};
  }
  const double w = std::sqrt(1.0 - q) * std::abs(u);
  return {beta_shape_from_q(q), w * w, (1.0 - w) * (1.0 + w)};
}

double log_beta_half(double shape) {
  return boost::math::lgamma(shape) + boost::math::lgamma(0.5) - boost::math::lgamma(shape + 0.5);
}

// P(U < -|u|) for q != 1, inside the support.
double lower_tail(double q, double u) {
  if (q > 1.0) {
    // Far tail of a heavy q-Gaussian: 1 - r = n/(n + t^2) ~ n/t^2 underflows (t up to ~1e190
    // for q near 3) while the tail probability does not. With x = 1 - r < 1e-250 the leading
    // term I_x(A, 1/2) = x^A / (A B(A, 1/2)) is exact to double precision.
    const double n = student_t_dof_from_q(q);
    const double log_x = 2.0 * (0.5 * std::log(n) - std::log(std::sqrt(3.0 - q) * std::abs(u)));
    if (log_x < std::log(kTinyTailArgument)) {
      const double shape = 0.5 * n;
      return 0.5 * std::exp(shape * log_x - std::log(shape) - log_beta_half(shape));
    }
  }
  const TailArgument arg = tail_argument(q, u);
  if (arg.r < 0.5) return 0.5 * boost::math::ibetac(0.5, arg.shape, arg.r);
  return 0.5 * boost::math::ibeta(arg.shape, 0.5, arg.r_complement);
}

// The lower-tail probability at standardised u (location 0, scale 1).
double standard_cdf(double q, double u) {
  if (std::isinf(u)) return u < 0.0 ? 0.0 : 1.0;
  if (q == 1.0) return 0.5 * boost::math::erfc(-u);
  if (q < 1.0 && std::sqrt(1.0 - q) * std::abs(u) >= 1.0) return u < 0.0 ? 0.0 : 1.0;
  const double tail = lower_tail(q, u);
  return u < 0.0 ? tail : 1.0 - tail;
}

// Standardised quantile for p in (0, 1/2); the upper half follows by symmetry.
double standard_lower_quantile(double q, double p) {
  if (q == 1.0) return -boost::math::erfc_inv(2.0 * p);
  // Invert 2p = I_{1-r}(A, 1/2): ibeta_inv returns 1 - r and, through its last argument, r
  // itself computed without cancellation, so both limits keep their accuracy.
  const double shape = q > 1.0 ? 0.5 * student_t_dof_from_q(q) : beta_shape_from_q(q);
  double r = 0.0;
  const double r_complement = boost::math::ibeta_inv(shape, 0.5, 2.0 * p, &r);
  if (q > 1.0) {
    const double n = 2.0 * shape;
    if (r_complement < kTinyTailArgument) {
      // Far tail of a very heavy q-Gaussian (q near 3, p <= 1e-10): 1 - r underflows although
      // t (up to ~1e190) does not. There I_x(A, 1/2) = x^A / (A B(A, 1/2)) (1 + O(x)) with
      // x = 1 - r < 1e-250, so log x follows in closed form and t = sqrt(n/x).
      const double log_x = (std::log(2.0 * p) + std::log(shape) + log_beta_half(shape)) / shape;
      return -std::sqrt(n) * std::exp(-0.5 * log_x) / std::sqrt(3.0 - q);
    }
    const double t = std::sqrt(n * r / r_complement);  // t^2 = n r/(1 - r)
    return -t / std::sqrt(3.0 - q);
  }
  return -std::sqrt(r) / std::sqrt(1.0 - q);  // w = -sqrt(r)
}

}  // namespace

QGaussian::QGaussian(double q, double location, double scale)
    : q_(q), location_(location), scale_(scale) {
  validate_q("QGaussian", q);
  require_finite("QGaussian", "location", location);
  require_finite("QGaussian", "scale", scale);
  if (!(scale > 0.0)) throw InvalidParameter("QGaussian", "scale", scale, "must be > 0");
}

QGaussian unit_variance_qgaussian(double q) {
  validate_q("unit_variance_qgaussian", q);
  if (!(q < 5.0 / 3.0)) {
    throw InvalidParameter("unit_variance_qgaussian", "q", q,
                           "must be < 5/3: the variance is infinite for q >= 5/3");
  }
  return QGaussian(q, 0.0, std::sqrt(5.0 - 3.0 * q));
}

double normalisation(double q) {
  validate_q("normalisation", q);
  constexpr double kSqrtPi = 1.7724538509055160273;  // sqrt(pi)
  if (q == 1.0) return kSqrtPi;
  if (q < 1.0) {
    // 2 sqrt(pi) sqrt(b) G(b)/G(b + 1/2) / (3 - q), b = 1/(1-q): the form of the header with
    // 1/sqrt(1-q) = sqrt(b) and (3-q)/(2(1-q)) = b + 1/2.
    const double b = 1.0 / (1.0 - q);
    return 2.0 * kSqrtPi * std::sqrt(b) * gamma_half_ratio(b) / (3.0 - q);
  }
  // sqrt(pi/(q-1)) G(a - 1/2)/G(a), a = 1/(q-1), since (3-q)/(2(q-1)) = a - 1/2.
  const double a = 1.0 / (q - 1.0);
  return kSqrtPi * std::sqrt(a) * gamma_half_ratio(a - 0.5);
}

double log_normalisation(double q) { return std::log(normalisation(q)); }

double log_pdf(const QGaussian& g, double x) {
  if (std::isnan(x)) throw InvalidParameter("log_pdf", "x", x, "must not be NaN");
  const double q = g.q();
  const double u = standardised(g, x);
  const double log_scale_norm = std::log(g.scale()) + log_normalisation(q);
  if (q == 1.0) return -u * u - log_scale_norm;
  const double base_minus_one = -(1.0 - q) * u * u;
  if (base_minus_one <= -1.0) return -kInf;  // outside the compact support (q < 1)
  return std::log1p(base_minus_one) / (1.0 - q) - log_scale_norm;
}

double pdf(const QGaussian& g, double x) {
  if (std::isnan(x)) throw InvalidParameter("pdf", "x", x, "must not be NaN");
  if (std::isinf(x)) return 0.0;
  return std::exp(log_pdf(g, x));
}

double cdf(const QGaussian& g, double x) {
  if (std::isnan(x)) throw InvalidParameter("cdf", "x", x, "must not be NaN");
  return standard_cdf(g.q(), standardised(g, x));
}

double cdf_complement(const QGaussian& g, double x) {
  if (std::isnan(x)) throw InvalidParameter("cdf_complement", "x", x, "must not be NaN");
  return standard_cdf(g.q(), -standardised(g, x));  // symmetry about the location
}

double quantile(const QGaussian& g, double p) {
  if (std::isnan(p) || p < 0.0 || p > 1.0) {
    throw InvalidParameter("quantile", "p", p, "must be in [0, 1]");
  }
  if (p == 0.0) return support(g).first;
  if (p == 1.0) return support(g).second;
  if (p == 0.5) return g.location();  // exact by symmetry
  const double u =
      p <= 0.5 ? standard_lower_quantile(g.q(), p) : -standard_lower_quantile(g.q(), 1.0 - p);
  return g.location() + g.scale() * u;
}

std::pair<double, double> support(const QGaussian& g) {
  if (g.q() >= 1.0) return {-kInf, kInf};
  const double half_width = g.scale() / std::sqrt(1.0 - g.q());
  return {g.location() - half_width, g.location() + half_width};
}

Variance Variance::infinite() noexcept { return Variance(kInf, false); }

Variance variance(const QGaussian& g) {
  if (g.q() >= 5.0 / 3.0) return Variance::infinite();
  return Variance::finite(g.scale() * g.scale() / (5.0 - 3.0 * g.q()));
}

}  // namespace anomdiff::nlde
