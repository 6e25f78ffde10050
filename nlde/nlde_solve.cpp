#include "nlde/nlde_solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/errors.hpp"
#include "nlde/barenblatt.hpp"
#include "nlde/q_maps.hpp"
#include "nlde/qgaussian.hpp"
#include "nlde/richardson.hpp"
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

// The exact cell averages, as cell_average(b, length f_i, length f_(i+1), t) (nlde/barenblatt.hpp)
// computes them, bit for bit, but with one q-Gaussian and one tail probability per face instead
// of a q-Gaussian and two tail probabilities per cell (the incomplete beta function dominated
// the cost of a small solve).
std::vector<double> exact_cell_averages(const Barenblatt& b,
                                        const Grid& grid,
                                        double length,
                                        double t) {
  const QGaussian g = profile(b, t);
  const auto f = grid.faces();
  std::vector<double> tail(f.size());  // cdf_complement(g, |x_j|)
  for (std::size_t j = 0; j < f.size(); ++j) tail[j] = cdf_complement(g, std::abs(length * f[j]));
  std::vector<double> p(grid.cells());
  for (int i = 0; i < grid.cells(); ++i) {
    const double lo = length * f[i];
    const double hi = length * f[i + 1];
    // As mass_between: both ends in one tail, a difference of the small tail probabilities.
    const double fraction = lo >= 0.0   ? tail[i] - tail[i + 1]
                            : hi <= 0.0 ? tail[i + 1] - tail[i]
                                        : 1.0 - tail[i] - tail[i + 1];
    p[i] = b.mass() * std::max(fraction, 0.0) / (hi - lo);
  }
  return p;
}

// One mesh, integrated: the grid, the initial data and the CVODE result, all in the solver's
// variables (P = lambda p in xi when self-similar).
struct Level {
  MeshSpec spec;
  Grid grid;
  std::vector<double> p0;
  MolSolution solution;
  double rtol = 0.0;
  double atol_max = 0.0;
};

// What every mesh of one solve() shares.
struct Setup {
  const NldeProblem* problem;
  bool self_similar;
  double length0;      // lambda(t0) (1 in physical mode)
  double length_last;  // lambda(t_last)
  MolEquation equation;
  std::vector<double> t_solver;
  double t0_solver;
  double exact_mass;  // the mass of the reference source solution (set by the first level)
  [[nodiscard]] double length_at(double t) const {
    return self_similar ? similarity_length(problem->nu, problem->D, t) : 1.0;
  }
};

std::vector<double> initial_data(const NldeProblem& problem, const Grid& grid, double length0) {
  std::vector<double> p0;
  switch (problem.initial) {
    case InitialKind::kExact:
      p0 = exact_cell_averages(Barenblatt(problem.nu, problem.D, problem.mass), grid, length0,
                               problem.t0);
      break;
    case InitialKind::kGaussian: {
      const Barenblatt b(problem.nu, problem.D, problem.mass);
      const Variance v = variance(profile(b, problem.t0));
      const double var = problem.gaussian_variance > 0.0 ? problem.gaussian_variance
                         : v.is_finite()                 ? v.value()
                                                         : std::pow(scale(b, problem.t0), 2);
      p0 = gaussian_cell_averages(grid, length0, problem.mass, var);
      break;
    }
    case InitialKind::kProfile:
      p0 = interpolate_profile(problem, grid, length0);
      break;
  }
  return p0;
}

// The per-cell absolute tolerances of `options` for this mesh (see SolverOptions and the
// header's accuracy controller).
std::vector<double> absolute_tolerances(const Setup& s,
                                        const Grid& grid,
                                        const std::vector<double>& p0,
                                        const SolverOptions& options) {
  const NldeProblem& problem = *s.problem;
  if (!options.atol_vector.empty()) return options.atol_vector;
  std::vector<double> atol(grid.cells(), options.atol);
  // The floor keeps atol_i > 0 where rtol * p underflows.
  constexpr double kFloor = 1e-300;
  if (problem.nu >= 1.0) return atol;
  if (options.accuracy > 0.0) {
    // The absolute atol already bounds the L1 of atol-size errors by accuracy/10 (L1
    // contraction: the equation does not amplify them). For source-type data the tails are
    // algebraic at every time and are integrated relative to their size (from the initial
    // data themselves, as solve() does from the exact solution without accuracy); other data
    // (a Gaussian's 1e-300 tails) would demand a relative accuracy on values that fast
    // diffusion is about to overwrite (CVODE then fails with h ~ 1e-73).
    if (problem.initial != InitialKind::kExact) return atol;
    for (int i = 0; i < grid.cells(); ++i) {
      if (p0[i] > 0.0) atol[i] = std::max(kFloor, std::min(options.atol, options.rtol * p0[i]));
    }
    return atol;
  }
  if (!options.scale_atol_by_exact) return atol;
  // Only fast diffusion has algebraic tails whose relative accuracy matters; for nu >= 1 the
  // exact values fall to 0 (the front) or to Gaussian tails, where a tiny atol would only make
  // CVODE resolve noise. The exact unknowns at the first and last time (one stationary P when
  // self-similar).
  const Barenblatt exact(problem.nu, problem.D, s.exact_mass);
  std::vector<double> e0 = exact_cell_averages(exact, grid, s.length0, problem.t0);
  std::vector<double> e1;
  if (s.self_similar) {
    for (double& v : e0) v *= s.length0;
  } else {
    e1 = exact_cell_averages(exact, grid, 1.0, problem.times.back());
  }
  for (int i = 0; i < grid.cells(); ++i) {
    const double smallest = s.self_similar ? e0[i] : std::min(e0[i], e1[i]);
    if (smallest > 0.0) atol[i] = std::max(kFloor, std::min(options.atol, options.rtol * smallest));
  }
  return atol;
}

Level run_level(Setup& s, const MeshSpec& spec, const SolverOptions& options) {
  const NldeProblem& problem = *s.problem;
  if (options.progress) {
    char line[96];
    std::snprintf(line, sizeof line, "mesh of %d cells, rtol %.3g", spec.cells, options.rtol);
    options.progress(line);
  }
  Level level{spec, make_grid(spec), {}, {}, options.rtol, 0.0};
  level.p0 = initial_data(problem, level.grid, s.length0);
  // In xi the unknown is P = lambda p.
  if (s.self_similar) {
    for (double& v : level.p0) v *= s.length0;
  }
  const double mass = total_mass(level.grid, level.p0);
  if (!(mass > 0.0)) {
    throw InvalidParameter("NldeProblem", "initial mass", mass,
                           "the initial data have no mass on the mesh");
  }
  if (!(s.exact_mass > 0.0)) {
    s.exact_mass = problem.initial == InitialKind::kProfile ? mass : problem.mass;
  }
  SolverOptions opts = options;
  opts.atol_vector = absolute_tolerances(s, level.grid, level.p0, options);
  level.atol_max = *std::max_element(opts.atol_vector.begin(), opts.atol_vector.end());
  opts.accuracy = 0.0;
  level.solution = integrate(s.equation, level.grid, level.p0, s.t0_solver, s.t_solver, opts);
  return level;
}

// The counters of several solves add up; the last order and step are the last solve's.
void add_stats(SolverStats& total, const SolverStats& s) {
  constexpr long SolverStats::*kCounters[] = {&SolverStats::steps,
                                              &SolverStats::rhs_evals,
                                              &SolverStats::jacobian_evals,
                                              &SolverStats::linear_setups,
                                              &SolverStats::error_test_fails,
                                              &SolverStats::nonlinear_iterations,
                                              &SolverStats::nonlinear_conv_fails};
  for (const auto counter : kCounters) total.*counter += s.*counter;
  total.last_order = s.last_order;
  total.last_step = s.last_step;
}

// The outputs of `profiles` (solver variables, one per output time reached) on `grid`.
void fill_outputs(NldeResult& result,
                  const Setup& s,
                  const Grid& grid,
                  const std::vector<double>& p0,
                  const std::vector<std::vector<double>>& profiles) {
  const NldeProblem& problem = *s.problem;
  result.mass_initial = total_mass(grid, p0);
  result.second_moment_initial = second_moment(grid, p0) * s.length0 * s.length0;
  const Barenblatt exact(problem.nu, problem.D, s.exact_mass);
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    const double t = problem.times[k];
    const double length = s.length_at(t);
    NldeOutput out;
    out.t = t;
    out.x.resize(grid.cells());
    out.width.resize(grid.cells());
    out.p = profiles[k];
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
    if (s.self_similar && problem.initial == InitialKind::kExact) {
      // The exact solution is stationary in xi: its cell averages are the initial data's
      // (P = lambda p), to rounding, at every time.
      out.p_exact.resize(grid.cells());
      for (int i = 0; i < grid.cells(); ++i) out.p_exact[i] = p0[i] / length;
    } else {
      out.p_exact = exact_cell_averages(exact, grid, length, t);
    }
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
}

// Richardson-extrapolated profiles (order 2 -> 4) of two nested levels, on the coarse grid.
std::vector<std::vector<double>> extrapolated(const Level& coarse, const Level& fine) {
  std::vector<std::vector<double>> out;
  const auto& c = coarse.solution.profiles;
  const auto& f = fine.solution.profiles;
  for (std::size_t k = 0; k < std::min(c.size(), f.size()); ++k) {
    out.push_back(richardson_extrapolate(c[k], restrict_to_coarse(fine.grid, f[k]), 2.0));
  }
  return out;
}

// The failure, if any, of a level, for the result's message.
bool failed(const Level& level, NldeResult& result) {
  if (level.solution.status == SolveStatus::kSuccess) return false;
  result.status = level.solution.status;
  result.message =
      "mesh of " + std::to_string(level.grid.cells()) + " cells: " + level.solution.message;
  return true;
}

// The powers of the cell size that the extrapolation removes, in order: nu <= 1, the h^2 of
// the scheme (-> fourth order); nu > 1 in self-similar mode (front-aligned faces), also the
// front's h^(1 + 1/(nu-1)) (nu = 2: the same power, one step), smaller first; nu > 1 in
// physical mode, none.
std::vector<double> extrapolation_powers(double nu, bool self_similar) {
  if (nu <= 1.0) return {2.0};
  // In x the front crosses cells and its error oscillates with its position in the front cell
  // (docs/nlde.md, porous-medium orders): no power series to extrapolate.
  if (!self_similar) return {};
  const double front = 1.0 + 1.0 / (nu - 1.0);
  if (std::abs(front - 2.0) < 0.05) return {2.0};
  return {std::min(front, 2.0), std::max(front, 2.0)};
}

// The profiles extrapolated from levels j-m .. j (m = powers.size()) by repeated Richardson
// steps (a Neville table), on mesh j-m, at every output time.
std::vector<std::vector<double>> extrapolate_levels(const std::map<int, Level>& levels,
                                                    int j,
                                                    const std::vector<double>& powers) {
  const int m = static_cast<int>(powers.size());
  std::size_t outputs = levels.at(j).solution.profiles.size();
  for (int l = j - m; l < j; ++l) {
    outputs = std::min(outputs, levels.at(l).solution.profiles.size());
  }
  std::vector<std::vector<double>> result;
  for (std::size_t t = 0; t < outputs; ++t) {
    // column[i]: level j-m+i's profile, then extrapolated in place, each step one mesh coarser.
    std::vector<std::vector<double>> column;
    for (int l = j - m; l <= j; ++l) column.push_back(levels.at(l).solution.profiles[t]);
    for (int step = 0; step < m; ++step) {
      for (int i = m; i > step; --i) {
        const Grid& fine = levels.at(j - m + i - step).grid;  // the mesh column[i] lives on
        column[i] = richardson_extrapolate(column[i - 1], restrict_to_coarse(fine, column[i]),
                                           powers[step]);
      }
    }
    result.push_back(std::move(column[m]));
  }
  return result;
}

// The controller of the header comment (options.accuracy > 0).
void solve_to_accuracy(NldeResult& result, Setup& s, const SolverOptions& options) {
  const NldeProblem& problem = *s.problem;
  const double eps = options.accuracy;
  const std::vector<double> powers = extrapolation_powers(problem.nu, s.self_similar);
  const int m = static_cast<int>(powers.size());
  result.order = problem.nu <= 1.0 ? 4 : 2;
  result.extrapolation_powers = powers;
  NldeProblem base = problem;
  base.cells = problem.half_line ? 16 : 32;
  if (problem.nu <= 1.0) base.tail_fraction = 1e-2 * eps;
  const MeshSpec spec0 = resolve_mesh(base);
  SolverOptions opts = options;
  opts.rtol = std::clamp(0.1 * eps, 1e-13, 1e-3);
  const double length = problem.half_line ? spec0.half_width : 2.0 * spec0.half_width;
  opts.atol = 0.1 * eps / length;
  opts.atol_vector.clear();
  result.rtol = opts.rtol;
  // The rate at which the extrapolated error falls per level: 16 for fourth order; with a front,
  // the front's power (measured 2^1.45 for nu = 3), at most 4 (a slower assumed rate makes the
  // estimate larger, i.e. safer).
  const double rate =
      problem.nu <= 1.0 ? 16.0 : std::exp2(std::min(2.0, 1.0 + 1.0 / (problem.nu - 1.0)));

  std::map<int, Level> levels;
  auto level = [&](int k) -> const Level& {
    auto it = levels.find(k);
    if (it == levels.end()) {
      MeshSpec spec = spec0;
      spec.cells = spec0.cells << k;
      it = levels.emplace(k, run_level(s, spec, opts)).first;
      result.mesh_cells.push_back(spec.cells);
      add_stats(result.stats, it->second.solution.stats);
      result.atol = std::max(result.atol, it->second.atol_max);
    }
    return it->second;
  };
  int k = m + 1;
  for (;;) {
    for (int l = k - m - 1; l <= k; ++l) {
      const Level& lv = level(l);
      if (failed(lv, result)) {
        fill_outputs(result, s, lv.grid, lv.p0, lv.solution.profiles);
        return;
      }
    }
    // E_k on mesh k-m and E_(k-1) on mesh k-1-m, compared at the last time on the coarser.
    const std::vector<std::vector<double>> now = extrapolate_levels(levels, k, powers);
    const std::vector<std::vector<double>> before = extrapolate_levels(levels, k - 1, powers);
    const Level& home = levels.at(k - m);
    const Level& coarser = levels.at(k - m - 1);
    const double estimate =
        l1_distance(coarser.grid, restrict_to_coarse(home.grid, now.back()), before.back()) /
        (rate - 1.0);
    char powers_text[64];
    if (m > 1) {
      std::snprintf(powers_text, sizeof powers_text, "%g, %g", powers[0], powers[1]);
    } else if (m == 0) {
      std::snprintf(powers_text, sizeof powers_text, "none");
    } else {
      std::snprintf(powers_text, sizeof powers_text, "%g", powers[0]);
    }
    char basis[240];
    std::snprintf(basis, sizeof basis,
                  "|E_k - E_(k-1)|/(%.3g - 1): extrapolated (powers of h: %s) from meshes %d..%d "
                  "and %d..%d",
                  rate, powers_text, coarser.grid.cells(), levels.at(k - 1).grid.cells(),
                  home.grid.cells(), levels.at(k).grid.cells());
    result.error_estimate_basis = basis;
    result.error_estimate = estimate;
    if (estimate <= eps || levels.at(k).grid.cells() * 2 > options.max_cells) {
      result.mesh = home.spec;
      fill_outputs(result, s, home.grid, home.p0, now);
      if (estimate > eps) {
        char message[200];
        std::snprintf(message, sizeof message,
                      "accuracy %.3g not reached within max_cells = %d: estimate %.3g (finest "
                      "mesh %d cells)",
                      eps, options.max_cells, estimate, levels.at(k).grid.cells());
        result.status = SolveStatus::kFailure;
        result.message = message;
      } else {
        result.status = SolveStatus::kSuccess;
        result.message = "reached the last output time; estimated L1 error <= accuracy";
      }
      return;
    }
    // The level at which the estimate is predicted to fall below eps (at least one more).
    const double predicted = std::ceil(std::log(estimate / eps) / std::log(rate));
    k += std::isfinite(predicted) ? std::clamp(static_cast<int>(predicted), 1, 20) : 1;
    while ((spec0.cells << k) > options.max_cells) --k;
  }
}

}  // namespace

NldeResult solve(const NldeProblem& problem, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  NldeResult result;
  result.problem = problem;
  result.mesh = resolve_mesh(problem);  // validates the problem
  result.q = q_from_nu(problem.nu);
  result.gamma_exact = msd_exponent_from_q(result.q);
  result.self_similar = uses_self_similar(problem);
  result.exact_known = problem.initial == InitialKind::kExact;
  result.accuracy = options.accuracy;
  result.order = problem.order;
  validate(options, result.mesh.cells);

  Setup s{&problem, result.self_similar, 1.0, 1.0, {}, {}, 0.0, 0.0};
  s.length0 = s.length_at(problem.t0);
  s.length_last = s.length_at(problem.times.back());
  s.equation = s.self_similar ? self_similar_equation(problem.nu) : MolEquation{};
  if (!s.self_similar) {
    s.equation.nu = problem.nu;
    s.equation.D = problem.D;
    s.equation.left = problem.left;
    s.equation.right = problem.right;
  }
  s.t_solver.resize(problem.times.size());
  std::transform(problem.times.begin(), problem.times.end(), s.t_solver.begin(),
                 [&](double t) { return s.self_similar ? std::log(t) : t; });
  s.t0_solver = s.self_similar ? std::log(problem.t0) : problem.t0;

  if (options.accuracy > 0.0) {
    solve_to_accuracy(result, s, options);
  } else {
    result.rtol = options.rtol;
    const Level coarse = run_level(s, result.mesh, options);
    result.mesh_cells.push_back(coarse.grid.cells());
    add_stats(result.stats, coarse.solution.stats);
    result.atol = coarse.atol_max;
    result.status = coarse.solution.status;
    result.message = coarse.solution.message;
    if (problem.order == 4 && !failed(coarse, result)) {
      result.extrapolation_powers = {2.0};
      MeshSpec fine_spec = result.mesh;
      fine_spec.cells *= 2;
      const Level fine = run_level(s, fine_spec, options);
      result.mesh_cells.push_back(fine.grid.cells());
      add_stats(result.stats, fine.solution.stats);
      result.atol = std::max(result.atol, fine.atol_max);
      if (failed(fine, result)) {
        fill_outputs(result, s, fine.grid, fine.p0, fine.solution.profiles);
      } else {
        const auto& c = coarse.solution.profiles.back();
        const auto f = restrict_to_coarse(fine.grid, fine.solution.profiles.back());
        result.error_estimate = l1_distance(coarse.grid, f, c) / 3.0;
        result.error_estimate_basis = "|F - C|/3 of meshes " + std::to_string(coarse.grid.cells()) +
                                      " and " + std::to_string(fine.grid.cells()) +
                                      ": the 2N solution's error, a bound for the extrapolated one";
        fill_outputs(result, s, coarse.grid, coarse.p0, extrapolated(coarse, fine));
      }
    } else {
      fill_outputs(result, s, coarse.grid, coarse.p0, coarse.solution.profiles);
    }
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace anomdiff::nlde
