// An independent, multiprecision re-implementation of the exact NLDE source solution and of
// the seed paper's printed form of it, for residual checks (tests only). Written from the
// derivation in docs/nlde_exact_solution.md, not from nlde/barenblatt.cpp.
#pragma once

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

namespace anomdiff::nlde::reference {

using Real = boost::multiprecision::cpp_bin_float_50;

// C_q = integral of e_q(-u^2) du (docs/qgaussian.md), in 50-digit arithmetic.
inline Real normalisation_mp(const Real& q) {
  const Real pi = boost::math::constants::pi<Real>();
  if (q == 1) return sqrt(pi);
  if (q < 1) {
    return 2 * sqrt(pi) * boost::math::tgamma(Real(1 / (1 - q))) /
           ((3 - q) * sqrt(1 - q) * boost::math::tgamma(Real((3 - q) / (2 * (1 - q)))));
  }
  return sqrt(pi) * boost::math::tgamma(Real((3 - q) / (2 * (q - 1)))) /
         (sqrt(q - 1) * boost::math::tgamma(Real(1 / (q - 1))));
}

// e_q(-y), y >= 0.
inline Real q_exp_minus_mp(const Real& q, const Real& y) {
  if (q == 1) return exp(-y);
  const Real base = 1 - (1 - q) * y;
  if (base <= 0) return Real(0);
  return pow(base, 1 / (1 - q));
}

// A profile amplitude * e_q(-x^2/(c (D t)^(2 beta))) with beta = 1/(3 - q).
struct Profile {
  Real q, D, amplitude_constant, width2_constant;  // p = a/(Dt)^beta e_q(-x^2/(w2 (Dt)^2beta))
  Real operator()(const Real& x, const Real& t) const {
    const Real beta = 1 / (3 - q);
    const Real tau = D * t;
    return amplitude_constant / pow(tau, beta) *
           q_exp_minus_mp(q, x * x / (width2_constant * pow(tau, 2 * beta)));
  }
};

// The derived solution (Eqs. E5-E6): s^(3-q) = 2(2-q)(3-q)(M/C_q)^(1-q), amplitude M/(C_q s).
inline Profile derived_solution(const Real& q, const Real& D, const Real& mass) {
  const Real c = normalisation_mp(q);
  const Real s = pow(2 * (2 - q) * (3 - q) * pow(mass / c, 1 - q), 1 / (3 - q));
  return Profile{q, D, mass / (c * s), s * s};
}

// The seed paper's printed form (Eq. nlde2): A_q/(sqrt(3-q)(Dt)^(1/(3-q))) *
// e_q(-x^2/((3-q)(Dt)^(2/(3-q)))).
inline Profile seed_printed(const Real& q, const Real& D, const Real& a_q) {
  return Profile{q, D, a_q / sqrt(3 - q), 3 - q};
}

// Relative residual |p_t - D (p^nu)_xx| / (|p_t| + |D (p^nu)_xx|) of `p` for the equation with
// diffusivity `D_equation`, by central differences in 50-digit arithmetic: steps 1e-12 t and
// 1e-10 sigma give truncation ~1e-24 and 1e-20 and rounding ~1e-38 and 1e-30.
inline Real relative_residual(const Profile& p,
                              const Real& D_equation,
                              const Real& x,
                              const Real& t) {
  const Real nu = 2 - p.q;
  const Real sigma = sqrt(p.width2_constant) * pow(p.D * t, 1 / (3 - p.q));
  const Real dt = t * Real("1e-12");
  const Real dx = sigma * Real("1e-10");
  const Real p_t = (p(x, t + dt) - p(x, t - dt)) / (2 * dt);
  auto u = [&](const Real& y) { return pow(p(y, t), nu); };
  const Real u_xx = (u(x + dx) - 2 * u(x) + u(x - dx)) / (dx * dx);
  const Real residual = p_t - D_equation * u_xx;
  return abs(residual) / (abs(p_t) + abs(D_equation * u_xx));
}

}  // namespace anomdiff::nlde::reference
