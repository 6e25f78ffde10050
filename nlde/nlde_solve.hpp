// solve(problem, options): set up the mesh and initial data of an NldeProblem, integrate with
// the method-of-lines solver (nlde/mol_solver.hpp), and compare every output with the exact
// source solution of the same mass (nlde/barenblatt.hpp).
//
// Three ways to run:
//  * order 2 (default): one mesh of problem.cells cells; no error estimate (NaN).
//  * order 4 (nu <= 1): the meshes of N and 2N cells, Richardson-extrapolated onto N
//    (nlde/richardson.hpp); error_estimate = |F - C|/3, the estimated error of the 2N solution,
//    an upper bound for the extrapolated one's (which is O(N^-4)).
//  * options.accuracy = EPS > 0: the accuracy controller. It solves nested meshes
//    n_k = n_0 2^k (n_0 = 16 on a half line, 32 on the full line), in the mode of
//    problem.mode, and extrapolates the profiles of levels k-m..k onto mesh k-m by m Richardson
//    steps (a Neville table), E_k, removing the powers of h
//      - nu <= 1: h^2 (m = 1): fourth order;
//      - nu > 1, self-similar: h^2 and the front's h^(1 + 1/(nu-1)) (m = 2; one step at
//        nu = 2); physical: none (m = 0, the finest mesh: the moving front's error oscillates). On
//        front-aligned faces the front sits on a face of every level, so its error expands in
//        powers of h too; for nu = 3 the two steps cut the L1 error at 32 cells from 8e-4 to
//        1e-7, though the order stays ~1.45 (docs/nlde.md).
//    estimate_k = |E_k - E_(k-1)|/(rate - 1), at the last time on the coarser mesh, with rate 16
//    (nu <= 1) or 2^min(2, 1 + 1/(nu-1)) (with a front; measured 2^1.45 for nu = 3). It stops
//    at the first level with estimate <= EPS, jumping to the level the rate predicts. Time
//    tolerances follow EPS: rtol = EPS/10 and atol = EPS/(20 L) (atol-size noise over the whole
//    domain [-L, L] adds at most EPS/10 to the L1), for nu < 1 also at most rtol times the
//    initial data in each cell (the tails relative); for nu <= 1 the domain leaves out
//    EPS/100 of the mass. A controller that reaches max_cells without the estimate below EPS
//    returns status failure with the best profile and its estimate.
#pragma once

#include <limits>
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
  bool self_similar = false;  // the mode problem.mode resolved to
  int order = 2;              // spatial order of the returned profiles (4: extrapolated)
  // True when the initial data are the exact solution's (InitialKind::kExact): p_exact and the
  // errors are then the achieved errors. Otherwise p_exact is the source solution of equal
  // mass, a reference the solution approaches, and error_l1 a distance to it.
  bool exact_known = false;
  // The a-posteriori estimate of the L1 error at the last time (see above; NaN for one mesh)
  // and how it was formed.
  double error_estimate = std::numeric_limits<double>::quiet_NaN();
  std::string error_estimate_basis = "none: one mesh";
  double accuracy = 0.0;  // options.accuracy as asked (0: none)
  // The powers of the cell size removed by Richardson extrapolation (empty: none).
  std::vector<double> extrapolation_powers;
  std::vector<int> mesh_cells;  // cells of every mesh solved, in order
  double rtol = 0.0;            // the time tolerances used (atol: the largest entry)
  double atol = 0.0;
  SolverStats stats;  // summed over all meshes solved (last_order, last_step: the last mesh)
  SolveStatus status = SolveStatus::kNotRun;
  std::string message = "solve() was not called";
  double wall_seconds = 0.0;
};

// Throws InvalidParameter for a bad problem or options; integration failures (and an
// accuracy not reached within max_cells) are reported in the result's status and message.
[[nodiscard]] NldeResult solve(const NldeProblem& problem, const SolverOptions& options = {});

}  // namespace anomdiff::nlde
