#include "nlde/manufactured_solution.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/errors.hpp"
#include "nlde/mol_solver.hpp"
#include "nlde/richardson.hpp"

namespace anomdiff::nlde {

double CosineManufacturedSolution::p(double x, double t) const {
  return 1 + a * std::exp(-t) * std::cos(std::numbers::pi * x);
}

double CosineManufacturedSolution::source(double x, double t) const {
  constexpr double kPi = std::numbers::pi;
  const double e = a * std::exp(-t);
  const double v = p(x, t);
  const double px = -kPi * e * std::sin(kPi * x);
  const double pxx = -kPi * kPi * e * std::cos(kPi * x);
  const double uxx = nu * (nu - 1) * std::pow(v, nu - 2) * px * px + nu * std::pow(v, nu - 1) * pxx;
  return -e * std::cos(kPi * x) - D * uxx;
}

double CosineManufacturedSolution::average(double lo, double hi, double t) const {
  constexpr double kPi = std::numbers::pi;
  return 1 + a * std::exp(-t) * (std::sin(kPi * hi) - std::sin(kPi * lo)) / (kPi * (hi - lo));
}

namespace {

// The cell averages at t = 1 on `grid`, from exact averages at t = 0 (rtol 1e-11: the time error
// far below the finest spatial error, ~1e-6 at order 2 and ~1e-10 at order 4).
std::vector<double> solve_manufactured(const CosineManufacturedSolution& m, const Grid& g) {
  MolEquation e;
  e.nu = m.nu;
  e.D = m.D;
  e.source = [&m](double x, double t) { return m.source(x, t); };
  std::vector<double> p0(static_cast<std::size_t>(g.cells()));
  for (int i = 0; i < g.cells(); ++i) p0[i] = m.average(g.faces()[i], g.faces()[i + 1], 0.0);
  SolverOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  const std::vector<double> t_out = {1.0};
  MolSolution s = integrate(e, g, p0, 0.0, t_out, o);
  if (s.status != SolveStatus::kSuccess) {
    throw NumericalFailure("manufactured_l1_errors: " + s.message);
  }
  return std::move(s.profiles[0]);
}

}  // namespace

std::vector<double> manufactured_l1_errors(const CosineManufacturedSolution& m,
                                           MeshKind mesh,
                                           const std::vector<int>& cells,
                                           int order) {
  if (order != 2 && order != 4) {
    throw InvalidParameter("manufactured_l1_errors", "order", order, "must be 2 or 4");
  }
  std::vector<double> errors;
  for (int n : cells) {
    const Grid g = make_grid({mesh, n, 1.0, 0.4, false});
    std::vector<double> p = solve_manufactured(m, g);
    if (order == 4) {
      const Grid fine = make_grid({mesh, 2 * n, 1.0, 0.4, false});
      p = richardson_extrapolate(p, restrict_to_coarse(fine, solve_manufactured(m, fine)), 2.0);
    }
    double l1 = 0.0;
    for (int i = 0; i < n; ++i) {
      l1 += g.widths()[i] * std::abs(p[i] - m.average(g.faces()[i], g.faces()[i + 1], 1.0));
    }
    errors.push_back(l1);
  }
  return errors;
}

}  // namespace anomdiff::nlde
