#include "nlde/memory_estimate.hpp"

namespace anomdiff::nlde {

double estimate_solve_memory(const NldeProblem& problem, const SolverOptions& options) noexcept {
  const double outputs = static_cast<double>(problem.times.size());
  double cells = static_cast<double>(problem.cells);
  double largest = cells;
  if (options.accuracy > 0.0) {
    largest = static_cast<double>(options.max_cells);
    cells = 2.0 * largest;  // every level up to max_cells
  } else if (problem.order == 4) {
    largest = 2.0 * cells;  // the meshes of N and 2N cells
    cells = 3.0 * cells;
  }
  // The solver's working set lives on one mesh at a time; the outputs of every mesh are kept.
  return kSolveBytesPerCell * largest + kOutputBytesPerCell * outputs * cells;
}

}  // namespace anomdiff::nlde
