#include "nlde/manufactured_solution.hpp"

#include <cmath>
#include <numbers>

#include "nlde/errors.hpp"
#include "nlde/mol_solver.hpp"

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

std::vector<double> manufactured_l1_errors(const CosineManufacturedSolution& m,
                                           MeshKind mesh,
                                           const std::vector<int>& cells) {
  std::vector<double> errors;
  for (int n : cells) {
    const Grid g = make_grid({mesh, n, 1.0, 0.4, false});
    MolEquation e;
    e.nu = m.nu;
    e.D = m.D;
    e.source = [&m](double x, double t) { return m.source(x, t); };
    std::vector<double> p0(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) p0[i] = m.average(g.faces()[i], g.faces()[i + 1], 0.0);
    SolverOptions o;
    o.rtol = 1e-11;
    o.atol = 1e-13;
    const std::vector<double> t_out = {1.0};
    const MolSolution s = integrate(e, g, p0, 0.0, t_out, o);
    if (s.status != SolveStatus::success) {
      throw NumericalFailure("manufactured_l1_errors: " + s.message);
    }
    double l1 = 0.0;
    for (int i = 0; i < n; ++i) {
      l1 += g.widths()[i] *
            std::abs(s.profiles[0][i] - m.average(g.faces()[i], g.faces()[i + 1], 1.0));
    }
    errors.push_back(l1);
  }
  return errors;
}

}  // namespace anomdiff::nlde
