// The memory a solve() will need, from the problem's sizes alone, so that the CLI can refuse
// `--cells 1000000000` at once (exit 2, with the estimate) instead of growing until the kernel
// kills the process (issue 14, item 7). Per cell: CVODE's ~15 state vectors (BDF history up
// to order 5, weights, corrections, work) 120 B, the saved and the iteration band matrices of
// a tridiagonal Jacobian with LU fill (4 doubles a column each) 64 B, pivots 8 B, the grid's
// faces, centres and widths 24 B, the right-hand side's work arrays ~40 B: ~260 B, measured
// 266 MB for 1e6 cells and 2.6 GB for 1e7 (peak RSS, one output time). Every output time
// keeps x, width, p, p_exact and the solver's profile: 40 B. The estimate doubles the per-cell
// figure, an upper bound: what it refuses could not run, what it accepts may still be slow.
#pragma once

#include "nlde/mol_solver.hpp"
#include "nlde/nlde_problem.hpp"

namespace anomdiff::nlde {

inline constexpr double kSolveBytesPerCell = 512.0;
inline constexpr double kOutputBytesPerCell = 40.0;

// [bytes] for solve(problem, options): problem.cells (order 4: also 2 x cells) with its output
// times; under the accuracy controller the largest sequence it may solve (max_cells and the
// levels below it, 2 max_cells cells in all). Pure; any sizes (no overflow: doubles).
[[nodiscard]] double estimate_solve_memory(const NldeProblem& problem,
                                           const SolverOptions& options) noexcept;

}  // namespace anomdiff::nlde
