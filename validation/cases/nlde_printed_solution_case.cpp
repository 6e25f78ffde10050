#include "validation/cases/nlde_printed_solution_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "nlde/barenblatt.hpp"
#include "nlde/q_maps.hpp"
#include "nlde/qgaussian.hpp"

namespace anomdiff::validation {

namespace {

using Density = std::function<double(double x, double t)>;

// max |p_t - D (p^nu)_xx| / max |p_t| over |x| < 0.9 of the support's half width (or 3 scales),
// by second-order central differences: steps h_x = 1e-3 sigma and h_t = 1e-4 t give truncation
// ~1e-6 and rounding ~eps/h_x^2 ~ 1e-10 relative.
double relative_residual(
    const Density& p, double nu, double D, double sigma, double half_width, double t) {
  const double hx = 1e-3 * sigma;
  const double ht = 1e-4 * t;
  double worst = 0.0, scale = 0.0;
  for (int i = 0; i <= 60; ++i) {
    const double x = -half_width + 2.0 * half_width * i / 60.0;
    const double p_t = (p(x, t + ht) - p(x, t - ht)) / (2.0 * ht);
    const auto flux_potential = [&](double y) { return std::pow(p(y, t), nu); };
    const double laplacian =
        (flux_potential(x + hx) - 2.0 * flux_potential(x) + flux_potential(x - hx)) / (hx * hx);
    worst = std::max(worst, std::abs(p_t - D * laplacian));
    scale = std::max(scale, std::abs(p_t));
  }
  return worst / scale;
}

}  // namespace

Claim claim_printed_solution_solves_nlde() {
  Claim claim;
  claim.id = 4;
  claim.claim =
      "the printed solution p = A_q/(sqrt(3-q)(Dt)^(1/(3-q))) e_q(-x^2/[(3-q)(Dt)^(2/(3-q))]) "
      "solves dp/dt = D d^2(p^nu)/dx^2 as written (Sec. 4)";
  constexpr double kD = 1.0;
  constexpr double kT = 1.0;
  // The control's residual is the difference error (~1e-6); a genuine solution stays below
  // 1e-4, and a wrong diffusivity by a factor k shows a residual |1 - 1/k| ~ 0.1-1.
  constexpr double kSolvesBelow = 1e-4;
  std::string result = "relative PDE residual, printed form with A_q = 1/C_q (exact solution):";
  bool any_solves = false, controls_ok = true;
  for (double q : {-1.0, 0.0, 0.5, 1.0, 1.2, 1.5}) {
    const double nu = nlde::nu_from_q(q);
    const auto printed = [&](double x, double t) {
      const double sigma = std::sqrt(3.0 - q) * std::pow(kD * t, 1.0 / (3.0 - q));
      // A_q/sigma e_q(-x^2/sigma^2) with A_q = 1/C_q is the unit-mass q-Gaussian of scale sigma.
      return nlde::pdf(nlde::QGaussian(q, 0.0, sigma), x);
    };
    const nlde::Barenblatt exact(nu, kD, 1.0);
    const auto exact_density = [&](double x, double t) { return nlde::density(exact, x, t); };
    const double sigma_printed = std::sqrt(3.0 - q) * std::pow(kD * kT, 1.0 / (3.0 - q));
    const double sigma_exact = nlde::scale(exact, kT);
    const auto half_width = [&](double sigma) {
      return q < 1.0 ? 0.9 * sigma / std::sqrt(1.0 - q) : 3.0 * sigma;
    };
    const double r_printed =
        relative_residual(printed, nu, kD, sigma_printed, half_width(sigma_printed), kT);
    const double r_exact =
        relative_residual(exact_density, nu, kD, sigma_exact, half_width(sigma_exact), kT);
    any_solves = any_solves || r_printed < kSolvesBelow;
    controls_ok = controls_ok && r_exact < kSolvesBelow;
    char line[128];
    std::snprintf(line, sizeof line, " q = %g: %.3g (%.1e);", q, r_printed, r_exact);
    result += line;
  }
  claim.result = result;
  if (!controls_ok) {
    claim.verdict = Verdict::kInconclusive;
    claim.reason = "the exact solution's residual exceeded the difference-error bound 1e-4";
  } else {
    claim.verdict = any_solves ? Verdict::kHolds : Verdict::kFails;
    claim.reason =
        "residual above the 1e-4 difference-error bound at every q: the printed width "
        "sigma^2 = (3-q)(Dt)^(2/(3-q)) belongs to a rescaled diffusivity D_eff (D/2 at q = 1, "
        "0.606 D at q = 3/2) or, for q != 1, to one non-unit mass (docs/nlde_exact_solution.md); "
        "gamma = 2/(3-q) and the q = 3/2 shape are unaffected";
  }
  return claim;
}

}  // namespace anomdiff::validation
