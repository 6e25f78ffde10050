// The exact source solution of the nonlinear diffusion equation (seed paper, Eq. nlde)
//
//   dp/dt = D d^2(p^nu)/dx^2,   nu > 0, D > 0,   q = 2 - nu,   integral of p = M,
//
// the Barenblatt-Pattle solution (nu > 1), the heat kernel (nu = 1) and the Tsallis-Bukman
// solution (nu < 1), all one formula (derivation: docs/nlde_exact_solution.md, Eqs. E1-E6):
//
//   p(x, t) = M pdf_q(x; scale sigma(t)),      pdf_q = e_q(-u^2)/(C_q sigma), u = x/sigma,
//   sigma(t) = s_q (D t)^beta,                 beta = 1/(nu + 1) = 1/(3 - q),
//   s_q^(nu+1) = 2 nu (nu + 1) (M/C_q)^(nu-1)  (= 2 (2-q)(3-q) (M/C_q)^(1-q)),
//
// with C_q the q-Gaussian normalisation of nlde/qgaussian.hpp. At q = 1 this is
// sigma^2 = 4 D t, the heat kernel. t is measured from the instant of the point source.
// <x^2>(t) = M sigma(t)^2/(5 - 3q) grows as t^(2/(3-q)) for q < 5/3 (gamma = 2 beta).
#pragma once

#include "nlde/q_maps.hpp"
#include "nlde/qgaussian.hpp"

namespace anomdiff::nlde {

class Barenblatt {
 public:
  // Throws InvalidParameter naming nu, D or mass when one is <= 0 or not finite.
  explicit Barenblatt(double nu, double D = 1.0, double mass = 1.0);

  [[nodiscard]] double nu() const noexcept { return nu_; }
  [[nodiscard]] double q() const { return q_from_nu(nu_); }
  [[nodiscard]] double D() const noexcept { return D_; }
  [[nodiscard]] double mass() const noexcept { return mass_; }
  // beta = 1/(nu + 1): sigma(t) grows as (D t)^beta.
  [[nodiscard]] double beta() const noexcept { return 1.0 / (nu_ + 1.0); }
  // s_q of the header comment: sigma(t) = s_q (D t)^beta.
  [[nodiscard]] double scale_constant() const noexcept { return scale_constant_; }

 private:
  double nu_;
  double D_;
  double mass_;
  double scale_constant_;
};

// sigma(t) = s_q (D t)^beta. Throws InvalidParameter for t <= 0 or not finite (here and below).
[[nodiscard]] double scale(const Barenblatt& b, double t);
// The normalised spatial profile at time t: the q-Gaussian of scale sigma(t) (unit mass).
[[nodiscard]] QGaussian profile(const Barenblatt& b, double t);
// p(x, t).
[[nodiscard]] double density(const Barenblatt& b, double x, double t);
// The mass in [lo, hi] at time t, from the q-Gaussian cdf (its complement in the upper tail,
// so that far-tail cells keep their relative accuracy). Throws unless lo <= hi.
[[nodiscard]] double mass_between(const Barenblatt& b, double lo, double hi, double t);
// The exact cell average (1/(hi - lo)) * integral of p over [lo, hi]; throws unless lo < hi.
[[nodiscard]] double cell_average(const Barenblatt& b, double lo, double hi, double t);
// Integral of x^2 p over the line = M sigma^2/(5 - 3q). Throws InvalidParameter for
// q >= 5/3 (nu <= 1/3), where it is infinite.
[[nodiscard]] double second_moment(const Barenblatt& b, double t);
// Integral of x^2 p over [-L, L] (Gauss-Kronrod quadrature, relative accuracy ~1e-14): what a
// solver on the truncated domain [-L, L] should see; the difference to second_moment is the
// truncation bias of a finite domain (large for fast diffusion).
[[nodiscard]] double truncated_second_moment(const Barenblatt& b, double L, double t);
// The front position sigma/sqrt(1 - q) for nu > 1 (p = 0 for |x| >= front); +infinity for
// nu <= 1 (infinite support).
[[nodiscard]] double front(const Barenblatt& b, double t);
// The mass outside [-L, L] at time t (0 beyond the front for nu > 1).
[[nodiscard]] double tail_mass(const Barenblatt& b, double L, double t);
// The smallest L with tail_mass(b, L, t) <= fraction * M, for 0 < fraction < 1 (for nu > 1
// never beyond the front). Bisection on the tail mass, so accurate also for tiny fractions.
[[nodiscard]] double half_width_for_tail_mass(const Barenblatt& b, double fraction, double t);
// The smallest L (to 1e-6 relative) with 1 - truncated_second_moment(b, L, t)/second_moment(b, t)
// <= bias, 0 < bias < 1: the half width at which cutting the domain changes <x^2> by at most
// `bias` (relative). For fast diffusion this is far beyond the tail-mass half width, because
// x^2 p ~ |x|^(2 - 2/(q-1)) decays slowly (q = 1.6: bias ~ L^(-1/3)). Throws for q >= 5/3.
[[nodiscard]] double half_width_for_moment_bias(const Barenblatt& b, double bias, double t);
// The time at which the exact solution has a given second moment per unit mass (q < 5/3), e.g.
// to start at a given width.
[[nodiscard]] double time_for_variance(const Barenblatt& b, double variance);

}  // namespace anomdiff::nlde
