#include "validation/cases/nlde_verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "nlde/manufactured_solution.hpp"
#include "nlde/nlde_solve.hpp"
#include "nlde/observed_order.hpp"

namespace anomdiff::validation {

namespace {

std::string nu_label(const char* what, double nu) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%s, nu = %g", what, nu);
  return buffer;
}

nlde::NldeResult solve_half_line(double nu, int cells) {
  nlde::NldeProblem p;
  p.nu = nu;
  p.t0 = 1.0;
  p.times = {10.0};
  p.cells = cells;
  p.half_line = true;
  p.mode = nlde::SolveMode::kPhysical;  // the x-space scheme, as in nlde_convergence_test.cpp
  nlde::SolverOptions o;
  o.rtol = 1e-11;  // time error far below the finest L1 error (~1e-5)
  return nlde::solve(p, o);
}

// The 2 +- 0.1 on an observed order (NaN when a solve failed: the check fails).
Check second_order_check(const std::string& section,
                         std::string name,
                         std::string reference,
                         double order) {
  return order_check(order, std::abs(order - 2.0), 2.0, section, std::move(name),
                     std::move(reference), "the issue's 2 +- 0.1; measured |order - 2| decides");
}

}  // namespace

std::vector<Check> nlde_verification() {
  const std::string section = "NLDE solver";
  std::vector<Check> checks;
  const std::vector<int> meshes = {50, 100, 200, 400};
  for (double nu : {0.5, 1.0}) {
    std::vector<double> errors;
    bool ok = true;
    for (int n : meshes) {
      const nlde::NldeResult r = solve_half_line(nu, n);
      ok = ok && r.status == nlde::SolveStatus::kSuccess;
      errors.push_back(r.outputs.empty() ? std::numeric_limits<double>::quiet_NaN()
                                         : r.outputs.back().error_l1);
    }
    const double order =
        ok ? nlde::observed_order(meshes, errors) : std::numeric_limits<double>::quiet_NaN();
    checks.push_back(second_order_check(section, nu_label("observed L1 order, 50..400 cells", nu),
                                        "2 (second-order finite volumes), exact cell averages",
                                        order));
  }
  // The manufactured solution (tests/nlde/nlde_convergence_test.cpp): order 2 with a source,
  // porous-medium exponents included, without the exact solution's front.
  const std::pair<double, nlde::MeshKind> manufactured[] = {{0.5, nlde::MeshKind::kUniform},
                                                            {1.0, nlde::MeshKind::kSinh},
                                                            {2.0, nlde::MeshKind::kUniform},
                                                            {3.0, nlde::MeshKind::kSinh}};
  for (const auto& [nu, mesh] : manufactured) {
    const std::vector<int> cells = {25, 50, 100, 200};
    double order = std::numeric_limits<double>::quiet_NaN();
    try {
      order = nlde::observed_order(cells, nlde::manufactured_l1_errors({nu}, mesh, cells));
    } catch (const std::exception&) {
      // a failed solve leaves the order NaN: the check fails below
    }
    checks.push_back(second_order_check(
        section,
        nu_label("observed L1 order, manufactured solution, 25..200 cells", nu) + ", " +
            nlde::to_string(mesh) + " mesh",
        "2, exact cell averages of p = 1 + e^-t cos(pi x)/2 with its source", order));
  }
  for (double nu : {0.5, 1.0, 2.0}) {
    const nlde::NldeResult r = solve_half_line(nu, 400);
    const bool ok = r.status == nlde::SolveStatus::kSuccess && !r.outputs.empty();
    const double drift = ok ? std::abs(r.outputs.back().mass - r.mass_initial) / r.mass_initial
                            : std::numeric_limits<double>::quiet_NaN();
    checks.push_back(relative_error_check(section, nu_label("mass conservation, zero flux", nu),
                                          "initial discrete mass", drift, 1e-12,
                                          "conservative fluxes: round-off only (issue bound)"));
    Check positivity;
    positivity.section = section;
    positivity.name = nu_label("positivity: min p at t = 10", nu);
    positivity.reference = "p >= 0";
    positivity.measured = ok ? r.outputs.back().min_p : std::numeric_limits<double>::quiet_NaN();
    positivity.tolerance = 0.0;
    positivity.basis = "outputs must be nonnegative";
    positivity.digits = 0.0;
    positivity.verdict = ok && positivity.measured >= 0.0 ? Verdict::kHolds : Verdict::kFails;
    checks.push_back(positivity);
  }
  return checks;
}

}  // namespace anomdiff::validation
