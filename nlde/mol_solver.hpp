// The method-of-lines time integrator: CVODE (variable-order BDF, Newton iteration) with the
// SUNDIALS band linear solver fed the analytic tridiagonal Jacobian of nlde/mol_rhs.hpp.
//
// Outcomes (Ceres Summary style): bad options throw InvalidParameter from validate(); a
// SUNDIALS set-up call that fails throws NumericalFailure naming the call and flag; a failure
// while stepping (CVode() < 0) returns a MolSolution with status = failure and a message that
// names the flag, t and the step size, holding the outputs reached so far. An exception thrown
// inside the right-hand side (a user source) is caught in the C callback, CVODE is told to stop
// (-1), and the exception is rethrown from integrate().
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "nlde/grid.hpp"
#include "nlde/mol_rhs.hpp"

namespace anomdiff::nlde {

struct SolverOptions {
  double rtol = 1e-8;               // CVODE relative tolerance
  double atol = 1e-14;              // absolute tolerance per cell, used when atol_vector is empty
  std::vector<double> atol_vector;  // per-cell absolute tolerances (size = cells), optional
  long max_steps = 1000000;         // CVODE mxstep: steps allowed between two outputs
  int max_order = 5;                // BDF order limit (1..5)
  double initial_step = 0.0;        // 0: CVODE estimates it
  double max_step = 0.0;            // 0: unbounded
  // CVODE inequality constraints p_i >= 0 on every step. Off by default: the scheme is
  // monotone and the outputs measured nonnegative without it (tests/nlde/mol_solver_test.cpp),
  // while CVODE's constraint handling alters steps in a way that breaks mass conservation at
  // the ~rtol level (measured 1e-9 relative at rtol = 1e-8, nu = 0.5; docs/nlde.md).
  bool nonnegative = false;
  // solve() only (nlde/nlde_solve.hpp), for nu < 1 when atol_vector is empty: cell i gets
  // atol_i = min(atol, rtol * min(exact_i(t0), exact_i(t_last))) where the exact cell average
  // is > 0, so that the far algebraic tails of fast diffusion (p ~ 1e-60 on a sinh mesh) are
  // integrated to relative accuracy rtol; their x^2-weighted share of <x^2> is not small.
  bool scale_atol_by_exact = true;
  // solve() only: the L1 error at the last time to reach, > 0 (0: off, solve `cells` as given).
  // solve() then picks the mode's mesh sequence, the domain, the spatial order and rtol/atol
  // itself and stops when its a-posteriori estimate is <= accuracy (nlde/nlde_solve.hpp);
  // rtol, atol and atol_vector here are ignored.
  double accuracy = 0.0;
  // solve() with accuracy only: the most cells a mesh of the sequence may have.
  int max_cells = 1 << 18;
  // solve() only: told before each mesh is solved ("mesh of 800 cells, rtol 1e-09"), for the
  // command's progress lines; empty: nothing is said.
  std::function<void(const std::string&)> progress;
};

// Throws InvalidParameter naming the field: rtol in (0, 0.1], atol >= 0 and finite (each entry
// of atol_vector too, which must have `cells` entries when given; not all zero), max_steps > 0,
// max_order in 1..5, steps >= 0, accuracy in [0, 0.5), max_cells >= 16.
void validate(const SolverOptions& options, int cells);

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;  // by the integrator (the Jacobian is analytic: none for it)
  long jacobian_evals = 0;
  long linear_setups = 0;
  long error_test_fails = 0;
  long nonlinear_iterations = 0;
  long nonlinear_conv_fails = 0;
  int last_order = 0;
  double last_step = 0.0;
};

enum class SolveStatus { kNotRun, kSuccess, kFailure };
[[nodiscard]] const char* to_string(SolveStatus status) noexcept;

struct MolSolution {
  std::vector<double> times;                  // the output times reached
  std::vector<std::vector<double>> profiles;  // cell averages at each time in `times`
  SolverStats stats;
  SolveStatus status = SolveStatus::kNotRun;
  std::string message = "integrate() was not called";
  double wall_seconds = 0.0;
};

// Integrates the semi-discretisation from (t0, p0) to each of t_out (strictly increasing,
// > t0). CVODE steps to each output exactly (stop time), so every output is a step result and
// satisfies the p >= 0 constraint.
[[nodiscard]] MolSolution integrate(const MolEquation& equation,
                                    const Grid& grid,
                                    std::span<const double> p0,
                                    double t0,
                                    std::span<const double> t_out,
                                    const SolverOptions& options = {});

}  // namespace anomdiff::nlde
