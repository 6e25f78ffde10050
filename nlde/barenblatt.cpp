#include "nlde/barenblatt.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace anomdiff::nlde {

namespace {

constexpr const char* kWhere = "Barenblatt";

void require_time(double t) {
  require_finite(kWhere, "t", t);
  if (!(t > 0.0)) throw InvalidParameter(kWhere, "t", t, "must be > 0 (time since the source)");
}

// s_q from s^(nu+1) = 2 nu (nu+1) (M/C_q)^(nu-1) (docs/nlde_exact_solution.md, Eq. E5),
// evaluated in logarithms: (M/C_q)^(nu-1) over- or underflows for large nu otherwise.
double compute_scale_constant(double nu, double mass) {
  const double log_s_power = std::log(2.0 * nu * (nu + 1.0)) +
                             (nu - 1.0) * (std::log(mass) - log_normalisation(q_from_nu(nu)));
  return std::exp(log_s_power / (nu + 1.0));
}

}  // namespace

Barenblatt::Barenblatt(double nu, double D, double mass) : nu_(nu), D_(D), mass_(mass) {
  require_finite(kWhere, "nu", nu);
  require_finite(kWhere, "D", D);
  require_finite(kWhere, "mass", mass);
  if (!(nu > 0.0)) throw InvalidParameter(kWhere, "nu", nu, "must be > 0");
  if (!(D > 0.0)) throw InvalidParameter(kWhere, "D", D, "must be > 0");
  if (!(mass > 0.0)) throw InvalidParameter(kWhere, "mass", mass, "must be > 0");
  scale_constant_ = compute_scale_constant(nu, mass);
}

double scale(const Barenblatt& b, double t) {
  require_time(t);
  return b.scale_constant() * std::pow(b.D() * t, b.beta());
}

QGaussian profile(const Barenblatt& b, double t) { return QGaussian(b.q(), 0.0, scale(b, t)); }

double density(const Barenblatt& b, double x, double t) {
  require_finite(kWhere, "x", x);
  return b.mass() * pdf(profile(b, t), x);
}

double mass_between(const Barenblatt& b, double lo, double hi, double t) {
  require_finite(kWhere, "lo", lo);
  require_finite(kWhere, "hi", hi);
  if (!(lo <= hi)) throw InvalidParameter(kWhere, "hi", hi, "must be >= lo");
  const QGaussian g = profile(b, t);
  // Both ends in one tail: difference of the tail probabilities there, which are small and
  // accurate, instead of a difference of two numbers close to 1.
  double fraction = 0.0;
  if (lo >= 0.0) {
    fraction = cdf_complement(g, lo) - cdf_complement(g, hi);
  } else if (hi <= 0.0) {
    fraction = cdf_complement(g, -hi) - cdf_complement(g, -lo);
  } else {
    fraction = 1.0 - cdf_complement(g, -lo) - cdf_complement(g, hi);
  }
  return b.mass() * std::max(fraction, 0.0);
}

double cell_average(const Barenblatt& b, double lo, double hi, double t) {
  if (!(lo < hi)) throw InvalidParameter(kWhere, "hi", hi, "must be > lo for a cell average");
  return mass_between(b, lo, hi, t) / (hi - lo);
}

double second_moment(const Barenblatt& b, double t) {
  const Variance v = variance(profile(b, t));
  if (!v.is_finite()) {
    throw InvalidParameter(kWhere, "nu", b.nu(),
                           "the second moment is infinite for nu <= 1/3 (q >= 5/3)");
  }
  return b.mass() * v.value();
}

double truncated_second_moment(const Barenblatt& b, double L, double t) {
  require_finite(kWhere, "L", L);
  if (!(L > 0.0)) throw InvalidParameter(kWhere, "L", L, "must be > 0");
  const QGaussian g = profile(b, t);
  // The whole compact support (nu > 1): the closed form; quadrature would meet the
  // (1 - u^2/u_f^2)^(1/(nu-1)) end-point singularity.
  if (L >= support(g).second) return second_moment(b, t);
  const double end = L;
  auto integrand = [&g](double x) { return x * x * pdf(g, x); };
  // Geometric panels [0, sigma], [sigma, 2 sigma], ...: each panel sees a smooth, non-stiff
  // piece of the algebraic tail, so a fixed 31-point Kronrod rule with light bisection suffices.
  constexpr unsigned kMaxDepth = 12;
  constexpr double kPanelTolerance = 1e-15;
  double total = 0.0;
  for (double a = 0.0, c = g.scale(); a < end; a = c, c *= 2.0) {
    total += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
        integrand, a, std::min(c, end), kMaxDepth, kPanelTolerance);
  }
  return 2.0 * b.mass() * total;
}

double front(const Barenblatt& b, double t) {
  const double sigma = scale(b, t);
  if (b.nu() <= 1.0) return std::numeric_limits<double>::infinity();
  return sigma / std::sqrt(1.0 - b.q());
}

double tail_mass(const Barenblatt& b, double L, double t) {
  require_finite(kWhere, "L", L);
  if (!(L >= 0.0)) throw InvalidParameter(kWhere, "L", L, "must be >= 0");
  return 2.0 * b.mass() * cdf_complement(profile(b, t), L);
}

double half_width_for_tail_mass(const Barenblatt& b, double fraction, double t) {
  require_finite(kWhere, "fraction", fraction);
  if (!(fraction > 0.0 && fraction < 1.0)) {
    throw InvalidParameter(kWhere, "fraction", fraction, "must be in (0, 1)");
  }
  const double sigma = scale(b, t);
  const double target = fraction * b.mass();
  double lo = 0.0;
  double hi = sigma;
  const double limit = front(b, t);
  while (tail_mass(b, hi, t) > target) {
    lo = hi;
    hi *= 2.0;
    if (hi >= limit) {
      hi = limit;
      break;
    }
    if (!std::isfinite(hi)) throw NumericalFailure("Barenblatt: tail-mass half width overflowed");
  }
  // Bisection to a relative width of 1e-13 (the tail mass is monotone in L).
  constexpr int kMaxBisections = 200;
  for (int i = 0; i < kMaxBisections && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tail_mass(b, mid, t) > target ? lo : hi) = mid;
  }
  return hi;
}

double half_width_for_moment_bias(const Barenblatt& b, double bias, double t) {
  require_finite(kWhere, "bias", bias);
  if (!(bias > 0.0 && bias < 1.0))
    throw InvalidParameter(kWhere, "bias", bias, "must be in (0, 1)");
  const double full = second_moment(b, t);  // throws for q >= 5/3
  const double limit = front(b, t);
  auto relative_bias = [&](double L) {
    return L >= limit ? 0.0 : 1.0 - truncated_second_moment(b, L, t) / full;
  };
  double lo = 0.0;
  double hi = scale(b, t);
  // Doubling to a bracket; a bias of 1e-300 would need L ~ 1e900 sigma at q -> 5/3.
  constexpr double kMaxScales = 1e250;
  while (relative_bias(hi) > bias) {
    lo = hi;
    hi *= 4.0;
    if (hi > kMaxScales * scale(b, t)) {
      throw NumericalFailure(
          "Barenblatt: no half width below 1e250 sigma gives a second-moment "
          "bias of " +
          format_double(bias));
    }
  }
  // Geometric bisection to 1e-6 relative: the bias is monotone and smooth in ln L.
  constexpr int kMaxBisections = 100;
  for (int i = 0; i < kMaxBisections && hi - lo > 1e-6 * hi; ++i) {
    const double mid = lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * hi;
    (relative_bias(mid) > bias ? lo : hi) = mid;
  }
  return hi;
}

double time_for_variance(const Barenblatt& b, double variance_per_mass) {
  require_finite(kWhere, "variance", variance_per_mass);
  if (!(variance_per_mass > 0.0)) {
    throw InvalidParameter(kWhere, "variance", variance_per_mass, "must be > 0");
  }
  if (!(b.q() < 5.0 / 3.0)) {
    throw InvalidParameter(kWhere, "nu", b.nu(), "the variance is infinite for nu <= 1/3");
  }
  // variance = s_q^2 (D t)^(2 beta)/(5 - 3q)  =>  D t = (variance (5-3q)/s_q^2)^(1/(2 beta)).
  const double dt =
      std::pow(variance_per_mass * (5.0 - 3.0 * b.q()) / (b.scale_constant() * b.scale_constant()),
               0.5 / b.beta());
  return dt / b.D();
}

}  // namespace anomdiff::nlde
