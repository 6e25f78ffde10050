// docs/nlde.md example: the porous-medium equation dp/dt = (p^2)_xx from the exact
// Barenblatt-Pattle profile at t0 = 1 to t = 10, compared with the exact solution.
#include <cstdio>

#include "anomdiff_version.hpp"
#include "nlde/barenblatt.hpp"
#include "nlde/nlde_solve.hpp"

int main() {
  using namespace anomdiff::nlde;
  std::printf("anomdiff %s\n", anomdiff::kVersionString);
  NldeProblem problem;  // defaults: D = 1, mass = 1, t0 = 1, exact initial data, zero flux
  problem.nu = 2.0;     // q = 2 - nu = 0: compact support
  problem.times = {2.0, 10.0};
  problem.cells = 200;
  SolverOptions options;  // CVODE BDF + band solver; rtol 1e-8, atol 1e-14
  options.rtol = 1e-9;
  const NldeResult result = solve(problem, options);
  if (result.status != SolveStatus::kSuccess) {
    std::fprintf(stderr, "solve failed: %s\n", result.message.c_str());
    return 1;
  }
  for (const NldeOutput& out : result.outputs) {
    std::printf("t = %5.1f  L1 error %.3e  mass %.15f  <x^2> %.6f (exact %.6f)\n", out.t,
                out.error_l1, out.mass, out.second_moment,
                second_moment(Barenblatt(problem.nu), out.t));
  }
  std::printf("gamma measured %.6f, exact %.6f; %ld steps, %ld RHS evaluations\n",
              result.gamma_measured, result.gamma_exact, result.stats.steps,
              result.stats.rhs_evals);
  // The example is also a test: it fails if the solution is not accurate.
  return result.outputs.back().error_l1 < 1e-4 ? 0 : 1;
}
