#include "validation/cases/nlde_claims_cases.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "nlde/nlde_solve.hpp"
#include "nlde/q_maps.hpp"
#include "nlde/qgaussian.hpp"

namespace anomdiff::validation {

namespace {

std::string format(const char* fmt, double a, double b, double c) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c);
  return buffer;
}

// L1 distance between the numerical profile, rescaled to unit mass and unit variance, and the
// unit-variance member of the q-Gaussian family: sum_i h_i |p_i/M - f(x_i/sigma)/sigma|.
double unit_variance_l1(const nlde::NldeOutput& out, double q_reference) {
  const double sigma = std::sqrt(out.second_moment / out.mass);
  const nlde::QGaussian reference(q_reference, 0.0, sigma * std::sqrt(5.0 - 3.0 * q_reference));
  double l1 = 0.0;
  for (std::size_t i = 0; i < out.p.size(); ++i) {
    l1 += out.width[i] * std::abs(out.p[i] / out.mass - nlde::pdf(reference, out.x[i]));
  }
  return l1;
}

}  // namespace

// The accuracy target for the measured exponent; the solver's own tests show the
// discretisation error of <x^2> is ~1e-5 at these meshes, so a correct scaling passes by far.
constexpr double kGammaTolerance = 1e-3;

GammaTable nlde_gamma_table(bool full) {
  GammaTable table;
  table.t_last = full ? 1e4 : 1e2;
  for (double q : {-1.0, 0.0, 0.5, 1.0, 1.2, 1.5}) {
    nlde::NldeProblem problem;
    problem.nu = nlde::nu_from_q(q);
    problem.t0 = 1.0;
    problem.times = {table.t_last};
    problem.cells = full ? 1600 : 400;
    // Even data on the half line; the sinh mesh resolves sigma(t0) and sigma(t_last) alike
    // (a uniform mesh sized for t_last under-resolves t0 and biases gamma by ~3e-3).
    problem.half_line = true;
    problem.mesh = nlde::MeshKind::kSinh;
    problem.mode = nlde::SolveMode::kPhysical;  // gamma from a moving profile
    problem.moment_bias = 1e-6;  // the domain for <x^2> (nlde::NldeProblem::moment_bias)
    nlde::SolverOptions options;
    options.rtol = 1e-10;  // time error far below the ~1e-5 spatial error of <x^2>
    const nlde::NldeResult r = nlde::solve(problem, options);
    GammaRow row;
    row.q = q;
    row.solved = r.status == nlde::SolveStatus::kSuccess;
    row.message = r.message;
    row.gamma_measured = r.gamma_measured;
    row.gamma_exact = r.gamma_exact;
    table.rows.push_back(row);
  }
  return table;
}

std::vector<Check> nlde_gamma_checks(const GammaTable& table) {
  std::vector<Check> checks;
  for (const GammaRow& row : table.rows) {
    Check c;
    c.section = "NLDE solver";
    c.name = format("gamma(q) from <x^2>(t), t = 1 to %.0f, q = %g", table.t_last, row.q, 0);
    c.reference = format("2/(3-q) = %.6f", row.gamma_exact, 0, 0);
    c.measured = row.solved ? std::abs(row.gamma_measured - row.gamma_exact) : std::nan("");
    c.tolerance = kGammaTolerance;
    c.basis = "the issue's 1e-3 on gamma; |gamma - 2/(3-q)| decides";
    c.digits = row.solved ? std::clamp(-std::log10(std::max(c.measured, 1e-16) / row.gamma_exact),
                                       0.0, 15.9)
                          : 0.0;
    c.verdict = row.solved && c.measured <= kGammaTolerance ? Verdict::kHolds : Verdict::kFails;
    checks.push_back(c);
  }
  return checks;
}

Claim claim_msd_scaling(const GammaTable& table) {
  Claim claim;
  claim.id = 1;
  claim.claim = "for the NLDE, <x^2> ~ t^(2/(3-q)) (Sec. 4, after Zanette 1999)";
  std::string result =
      "gamma measured (exact 2/(3-q)) from t = 1 to " + format("%.0f", table.t_last, 0, 0) + ":";
  double worst = 0.0;
  bool all_ran = true;
  for (const GammaRow& row : table.rows) {
    if (!row.solved) {
      all_ran = false;
      result += " q = " + format("%g", row.q, 0, 0) + ": solver failed (" + row.message + ");";
      continue;
    }
    worst = std::max(worst, std::abs(row.gamma_measured - row.gamma_exact));
    result += format(" q = %g: %.6f (%.6f);", row.q, row.gamma_measured, row.gamma_exact);
  }
  result += format(" worst |difference| = %.1e", worst, 0, 0);
  claim.result = result;
  if (!all_ran) {
    claim.verdict = Verdict::kInconclusive;
    claim.reason = "a solve failed; see the result";
  } else {
    claim.verdict = worst <= kGammaTolerance ? Verdict::kHolds : Verdict::kFails;
    claim.reason =
        "agreement within 1e-3 at every q (the solution is self-similar with "
        "sigma ~ t^(1/(3-q)), docs/nlde_exact_solution.md)";
  }
  return claim;
}

Claim claim_msd_scaling(bool full) { return claim_msd_scaling(nlde_gamma_table(full)); }

Claim claim_tends_to_gaussian(bool full) {
  Claim claim;
  claim.id = 5;
  claim.claim =
      "\"as time increases the solutions provided by the Tsallis formalism tend to a Gaussian "
      "for q < 5/3\" (Sec. 4)";
  const double t_last = full ? 1e6 : 1e3;
  std::string result =
      "Gaussian start (variance 0.1 at t0 = 1), unit-variance L1 distance at t = " +
      format("%.0e", t_last, 0, 0) + " to the Gaussian / to the q-Gaussian:";
  bool tends_to_gaussian = true;
  bool tends_to_q_gaussian = true;
  bool all_ran = true;
  for (double q : {0.5, 1.5}) {
    nlde::NldeProblem problem;
    problem.nu = nlde::nu_from_q(q);
    problem.t0 = 1.0;
    problem.times = {t_last};
    problem.initial = nlde::InitialKind::kGaussian;
    problem.gaussian_variance = 0.1;
    problem.cells = full ? 1600 : 600;
    const nlde::NldeResult r = nlde::solve(problem);
    if (r.status != nlde::SolveStatus::kSuccess) {
      all_ran = false;
      result += " q = " + format("%g", q, 0, 0) + ": solver failed (" + r.message + ");";
      continue;
    }
    const double to_gauss = unit_variance_l1(r.outputs.back(), 1.0);
    const double to_q = unit_variance_l1(r.outputs.back(), q);
    result += format(" q = %g: %.3g / %.3g;", q, to_gauss, to_q);
    // A profile "tends to" a shape when its distance to it is far below its distance to the
    // other candidate: the two unit-variance shapes are ~0.05-0.1 apart in L1 at these q.
    tends_to_gaussian = tends_to_gaussian && to_gauss < 0.1 * to_q;
    tends_to_q_gaussian = tends_to_q_gaussian && to_q < 0.1 * to_gauss;
  }
  claim.result = result;
  if (!all_ran) {
    claim.verdict = Verdict::kInconclusive;
    claim.reason = "a solve failed; see the result";
  } else if (tends_to_gaussian) {
    claim.verdict = Verdict::kHolds;
    claim.reason = "the late-time profile is closer to the Gaussian by 10x";
  } else if (tends_to_q_gaussian) {
    claim.verdict = Verdict::kFails;
    claim.reason =
        "the late-time profile approaches the q-Gaussian of the same q (the self-similar "
        "Barenblatt attractor), not the Gaussian; only for q = 1 are the two the same";
  } else {
    claim.verdict = Verdict::kInconclusive;
    claim.reason = "neither shape is 10x closer at this time; the full run goes further";
  }
  return claim;
}

}  // namespace anomdiff::validation
