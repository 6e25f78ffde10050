#include "nlde/nlde_solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "nlde/barenblatt.hpp"
#include "nlde/errors.hpp"
#include "nlde/qgaussian.hpp"
#include "nlde/self_similar.hpp"

namespace anomdiff::nlde {

namespace {

// Cell averages of mass * N(0, variance) over cells [f_i, f_i+1] scaled by `length`.
std::vector<double> gaussian_cell_averages(const Grid& grid,
                                           double length,
                                           double mass,
                                           double variance) {
  const QGaussian g(1.0, 0.0, std::sqrt(2.0 * variance));  // variance s^2/2
  const auto f = grid.faces();
  std::vector<double> p(grid.cells());
  for (int i = 0; i < grid.cells(); ++i) {
    const double lo = length * f[i];
    const double hi = length * f[i + 1];
    // Tail probabilities on the side of the cell, as in Barenblatt's mass_between.
    const double frac = lo >= 0.0   ? cdf_complement(g, lo) - cdf_complement(g, hi)
                        : hi <= 0.0 ? cdf_complement(g, -hi) - cdf_complement(g, -lo)
                                    : 1.0 - cdf_complement(g, -lo) - cdf_complement(g, hi);
    p[i] = mass * std::max(frac, 0.0) / (hi - lo);
  }
  return p;
}

// Linear interpolation of the user's points at the cell centres (x = length * centre), 0
// outside their range.
std::vector<double> interpolate_profile(const NldeProblem& problem,
                                        const Grid& grid,
                                        double length) {
  const auto& xs = problem.profile_x;
  const auto& ps = problem.profile_p;
  std::vector<double> p(grid.cells(), 0.0);
  const auto c = grid.centres();
  for (int i = 0; i < grid.cells(); ++i) {
    const double x = length * c[i];
    if (x < xs.front() || x > xs.back()) continue;
    const auto it = std::upper_bound(xs.begin(), xs.end(), x);
    const std::size_t k =
        it == xs.end() ? xs.size() - 1 : static_cast<std::size_t>(it - xs.begin());
    const double w = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
    p[i] = (1.0 - w) * ps[k - 1] + w * ps[k];
  }
  return p;
}

std::vector<double> exact_cell_averages(const Barenblatt& b,
                                        const Grid& grid,
                                        double length,
                                        double t) {
  const auto f = grid.faces();
  std::vector<double> p(grid.cells());
  for (int i = 0; i < grid.cells(); ++i)
    p[i] = cell_average(b, length * f[i], length * f[i + 1], t);
  return p;
}

}  // namespace

NldeResult solve(const NldeProblem& problem, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  NldeResult result;
  result.problem = problem;
  result.mesh = resolve_mesh(problem);  // validates the problem
  result.q = 2.0 - problem.nu;
  result.gamma_exact = 2.0 / (3.0 - result.q);
  const Grid grid = make_grid(result.mesh);
  validate(options, grid.cells());

  const bool ss = problem.self_similar;
  // Length scale of the computational coordinate: 1 (x) or lambda(t) (xi).
  auto length_at = [&](double t) { return ss ? similarity_length(problem.nu, problem.D, t) : 1.0; };
  const double length0 = length_at(problem.t0);

  std::vector<double> p0;
  switch (problem.initial) {
    case InitialKind::exact:
      p0 = exact_cell_averages(Barenblatt(problem.nu, problem.D, problem.mass), grid, length0,
                               problem.t0);
      break;
    case InitialKind::gaussian: {
      const Barenblatt b(problem.nu, problem.D, problem.mass);
      const Variance v = variance(profile(b, problem.t0));
      const double var = problem.gaussian_variance > 0.0 ? problem.gaussian_variance
                         : v.is_finite()                 ? v.value()
                                                         : std::pow(scale(b, problem.t0), 2);
      p0 = gaussian_cell_averages(grid, length0, problem.mass, var);
      break;
    }
    case InitialKind::profile:
      p0 = interpolate_profile(problem, grid, length0);
      break;
  }
  // In xi the unknown is P = lambda p.
  if (ss) {
    for (double& v : p0) v *= length0;
  }
  // Physical mass and second moment of the initial data (integral P dxi = integral p dx).
  result.mass_initial = total_mass(grid, p0);
  result.second_moment_initial = second_moment(grid, p0) * length0 * length0;
  if (!(result.mass_initial > 0.0)) {
    throw InvalidParameter("NldeProblem", "initial mass", result.mass_initial,
                           "the initial data have no mass on the mesh");
  }
  const double exact_mass =
      problem.initial == InitialKind::profile ? result.mass_initial : problem.mass;
  const Barenblatt exact(problem.nu, problem.D, exact_mass);

  MolEquation equation = ss ? self_similar_equation(problem.nu) : MolEquation{};
  if (!ss) {
    equation.nu = problem.nu;
    equation.D = problem.D;
    equation.left = problem.left;
    equation.right = problem.right;
  }
  std::vector<double> t_solver(problem.times.size());
  std::transform(problem.times.begin(), problem.times.end(), t_solver.begin(),
                 [&](double t) { return ss ? std::log(t) : t; });
  const double t0_solver = ss ? std::log(problem.t0) : problem.t0;
  SolverOptions opts = options;
  // Only fast diffusion has algebraic tails whose relative accuracy matters; for nu >= 1 the
  // exact values fall to 0 (the front) or to Gaussian tails, where a tiny atol would only make
  // CVODE resolve noise.
  if (opts.atol_vector.empty() && opts.scale_atol_by_exact && problem.nu < 1.0) {
    // The exact unknowns at the first and last time (stationary P when self-similar).
    const std::vector<double> e0 = exact_cell_averages(exact, grid, length0, problem.t0);
    const double length_last = length_at(problem.times.back());
    const std::vector<double> e1 =
        exact_cell_averages(exact, grid, length_last, problem.times.back());
    opts.atol_vector.resize(grid.cells());
    for (int i = 0; i < grid.cells(); ++i) {
      const double smallest =
          std::min(e0[i] * (ss ? length0 : 1.0), e1[i] * (ss ? length_last : 1.0));
      // The floor keeps atol_i > 0 where rtol * p underflows.
      constexpr double kFloor = 1e-300;
      opts.atol_vector[i] =
          smallest > 0.0 ? std::max(kFloor, std::min(opts.atol, opts.rtol * smallest)) : opts.atol;
    }
  }
  MolSolution sol = integrate(equation, grid, p0, t0_solver, t_solver, opts);

  for (std::size_t k = 0; k < sol.times.size(); ++k) {
    const double t = problem.times[k];
    const double length = length_at(t);
    NldeOutput out;
    out.t = t;
    out.x.resize(grid.cells());
    out.width.resize(grid.cells());
    out.p = sol.profiles[k];
    for (int i = 0; i < grid.cells(); ++i) {
      out.x[i] = length * grid.centres()[i];
      out.width[i] = length * grid.widths()[i];
      out.p[i] /= length;
    }
    out.min_p_raw = *std::min_element(out.p.begin(), out.p.end());
    if (out.min_p_raw < 0.0) {
      // Clamp, then rescale by (raw mass)/(clamped mass) = 1 - O(undershoot_mass): the output is
      // >= 0 and carries exactly the solver's (conserved) mass.
      const double raw_mass = total_mass(grid, out.p) * length;
      for (int i = 0; i < grid.cells(); ++i) {
        if (out.p[i] < 0.0) {
          out.undershoot_mass -= out.width[i] * out.p[i];
          out.p[i] = 0.0;
        }
      }
      if (grid.half_line()) out.undershoot_mass *= 2.0;
      const double factor = raw_mass / (total_mass(grid, out.p) * length);
      for (double& v : out.p) v *= factor;
    }
    out.p_exact = exact_cell_averages(exact, grid, length, t);
    out.mass = total_mass(grid, out.p) * length;
    out.second_moment = second_moment(grid, out.p) * length * length * length;
    out.min_p = *std::min_element(out.p.begin(), out.p.end());
    double l1 = 0.0;
    for (int i = 0; i < grid.cells(); ++i) {
      const double e = std::abs(out.p[i] - out.p_exact[i]);
      l1 += out.width[i] * e;
      out.error_linf = std::max(out.error_linf, e);
    }
    out.error_l1 = grid.half_line() ? 2.0 * l1 : l1;
    result.outputs.push_back(std::move(out));
  }
  if (!result.outputs.empty()) {
    const NldeOutput& last = result.outputs.back();
    result.gamma_measured =
        std::log(last.second_moment / result.second_moment_initial) / std::log(last.t / problem.t0);
  }
  result.stats = sol.stats;
  result.status = sol.status;
  result.message = sol.message;
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace anomdiff::nlde
