#include "nlde/accuracy_verdict.hpp"

#include <cstdio>

namespace anomdiff::nlde {

namespace {
std::string format(const char* pattern, double a, double b, double c = 0.0) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}
}  // namespace

std::string accuracy_shortfall(const NldeResult& r) {
  if (r.status != SolveStatus::kSuccess) return r.message;
  if (r.outputs.empty()) return "no output was computed";
  const double mass = r.mass_initial;
  // The solver's domain: [-L, L], or [0, L] holding half the mass (mirror symmetry).
  const double length = r.mesh.half_width * (r.mesh.half_line ? 1.0 : 2.0);
  const double held = r.mesh.half_line ? 0.5 * mass : mass;
  const double footprint = r.atol * length;
  if (!(footprint <= kOneDigitFraction * held)) {
    return format(
        "the absolute tolerance %.3g over the solver's domain of length %.3g lets a step err by "
        "%.3g in L1, more than a tenth of the mass: the time integration does not control this "
        "solution (its values are below atol; rescale, give a smaller SolverOptions.atol or use "
        "SolverOptions.accuracy)",
        r.atol, length, footprint);
  }
  const NldeOutput& last = r.outputs.back();
  if (r.exact_known && !(last.error_l1 <= kOneDigitFraction * mass)) {
    return format(
               "the L1 error to the exact solution at t = %.6g is %.3g, %.3g of the mass (over a "
               "tenth: not one correct digit): ",
               last.t, last.error_l1, last.error_l1 / mass) +
           "the mesh of " + std::to_string(r.mesh.cells) +
           " cells does not resolve the solution (use SolverOptions.accuracy or more cells)";
  }
  if (r.accuracy > 0.0 && r.exact_known && !(last.error_l1 <= kEstimateFactor * r.accuracy)) {
    return format(
        "the achieved L1 error %.3g exceeds the requested accuracy %.3g by more than the "
        "estimate's factor 3 (estimate %.3g): the error estimate failed",
        last.error_l1, r.accuracy, r.error_estimate);
  }
  return {};
}

}  // namespace anomdiff::nlde
