// solve(problem, options): set up the mesh and initial data of an NldeProblem, integrate with
// the method-of-lines solver (nlde/mol_solver.hpp), and compare every output with the exact
// source solution of the same mass (nlde/barenblatt.hpp).
#pragma once

#include <string>
#include <vector>

#include "nlde/grid.hpp"
#include "nlde/mol_solver.hpp"
#include "nlde/nlde_problem.hpp"

namespace anomdiff::nlde {

struct NldeOutput {
  double t = 0.0;
  std::vector<double> x;        // cell centres in x at time t (scaled by (Dt)^beta when
  std::vector<double> width;    // self-similar), and cell widths
  std::vector<double> p;        // numerical cell averages
  std::vector<double> p_exact;  // exact cell averages of the source solution of equal mass
  double mass = 0.0;            // full-line integrals of the numerical profile
  double second_moment = 0.0;
  double error_l1 = 0.0;    // sum h_i |p_i - p_exact_i| (full line)
  double error_linf = 0.0;  // max |p_i - p_exact_i|
  // The BDF steps can undershoot below 0 ahead of a porous-medium front by about atol (the
  // semi-discrete scheme itself keeps p >= 0). Outputs report p clamped to >= 0 and rescaled
  // by 1 - O(undershoot_mass) so that they carry the solver's conserved mass; the solver's
  // state is not touched. min_p_raw is the smallest value before clamping, undershoot_mass
  // the mass the clamping removed from the negative cells (sum h |p_i|; measured <= 1e-11).
  double min_p = 0.0;
  double min_p_raw = 0.0;
  double undershoot_mass = 0.0;
};

struct NldeResult {
  NldeProblem problem;  // as solved, defaults resolved in `mesh`
  MeshSpec mesh;
  double q = 0.0;
  double mass_initial = 0.0;  // of the discrete initial data
  double second_moment_initial = 0.0;
  std::vector<NldeOutput> outputs;
  // ln(<x^2>(t_last)/<x^2>(t0))/ln(t_last/t0) from the numerical profiles, and 2/(3-q).
  double gamma_measured = 0.0;
  double gamma_exact = 0.0;
  SolverStats stats;
  SolveStatus status = SolveStatus::not_run;
  std::string message = "solve() was not called";
  double wall_seconds = 0.0;
};

// Throws InvalidParameter for a bad problem or options; integration failures are reported in
// the result's status and message.
[[nodiscard]] NldeResult solve(const NldeProblem& problem, const SolverOptions& options = {});

}  // namespace anomdiff::nlde
