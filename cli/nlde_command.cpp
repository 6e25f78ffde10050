// `anomdiff nlde`: solve dp/dt = D (p^nu)_xx by the method of lines (nlde/nlde_solve.hpp) and
// compare with the exact source solution; write CSV (t,x,p,p_exact), JSON and a gnuplot PNG
// (profiles over their residual p - p_exact).
// All input is validated before anything is written; every output file appears whole or not
// at all (cli/atomic_output.hpp), so bad input leaves no file behind.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/atomic_output.hpp"
#include "cli/commands.hpp"
#include "cli/nlde_report.hpp"
#include "cli/provenance.hpp"
#include "core/errors.hpp"
#include "core/gnuplot_runner.hpp"
#include "dem/memory_estimate.hpp"
#include "nlde/accuracy_verdict.hpp"
#include "nlde/memory_estimate.hpp"
#include "nlde/nlde_solve.hpp"
#include "nlde/q_maps.hpp"

namespace anomdiff::cli {

namespace {

// The command's line in `anomdiff --help`.
constexpr const char* kNldeHelp =
    "Solve dp/dt = D d2(p^nu)/dx2 (method of lines, CVODE) and compare with the exact "
    "q-Gaussian source solution";

// Where the profile panel ends and the residual panel begins (fractions of the height), and the
// plot area's horizontal extent, the same for both panels so that their x axes line up; the
// keys go into the right margin.
constexpr double kResidualHeight = 0.36;
constexpr double kLeftEdge = 0.12, kRightEdge = 0.68;

// The gnuplot script: a semi-log overlay of numerical (points) and exact (lines) profiles, and
// under it the residual p - p_exact at each output time (linear). Without an exact solution
// (a --profile or a Gaussian start) the column p_exact holds the source solution of equal mass,
// which the numerical one approaches only as t grows: the lower panel then says so in its title
// and shows that difference, which is no error.
std::string plot_script(const std::string& data_path,
                        const std::string& png_path,
                        const nlde::NldeResult& r,
                        double x_max,
                        double peak) {
  std::ostringstream s;
  s.precision(10);
  s << "set terminal pngcairo size 1000,900 enhanced font 'sans,11'\n"
    << "set output '" << png_path << "'\n"
    << "set multiplot\n"
    << "set lmargin at screen " << kLeftEdge << "\nset rmargin at screen " << kRightEdge << "\n"
    << "set origin 0," << kResidualHeight << "\nset size 1," << 1 - kResidualHeight << "\n"
    << "set logscale y\nset format y '10^{%L}'\nset grid\n"
    << "set xlabel 'x'\nset ylabel 'p(x,t)'\n"
    << "set xrange [" << -x_max << ":" << x_max << "]\n"
    << "set yrange [" << 1e-8 * peak << ":" << 3 * peak << "]\n"
    << "set title 'dp/dt = D d^2(p^{nu})/dx^2,  nu = " << r.problem.nu << ", q = " << r.q
    << ", D = " << r.problem.D << "'\nset key outside right\nplot ";
  for (std::size_t k = 0; k < r.outputs.size(); ++k) {
    if (k > 0) s << ", ";
    s << "'" << data_path << "' index " << k
      << " using 1:($2 > 0 ? $2 : 1/0) with points pt 7 ps 0.4 lc " << k + 1
      << " title 'numerical t = " << r.outputs[k].t << "', '" << data_path << "' index " << k
      << " using 1:($3 > 0 ? $3 : 1/0) with lines lw 1.5 lc " << k + 1 << " dt 2 title "
      << (r.exact_known ? "'exact'" : "'source solution, equal mass'");
  }
  s << "\nset origin 0,0\nset size 1," << kResidualHeight << "\n"
    << "unset logscale y\nset format y '%.1e'\nset yrange [*:*]\n"
    << (r.exact_known ? "set ylabel 'p - p_{exact}'\nset title 'residual p - p_{exact}'\n"
                      : "set ylabel 'p - p_{source}'\nset title 'no exact solution for this "
                        "initial profile: p minus the source solution of equal mass (not an "
                        "error)'\n")
    << "plot ";
  for (std::size_t k = 0; k < r.outputs.size(); ++k) {
    if (k > 0) s << ", ";
    s << "'" << data_path << "' index " << k << " using 1:($2 - $3) with lines lw 1.5 lc " << k + 1
      << " title 't = " << r.outputs[k].t << "'";
  }
  s << "\nunset multiplot\n";
  return s.str();
}

// The plotted profiles, one gnuplot data set (index k) per output time: x p p_exact.
std::string plot_data(const nlde::NldeResult& r, double x_max) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& o : r.outputs) {
    for (std::size_t i = 0; i < o.x.size(); ++i) {
      if (std::abs(o.x[i]) <= x_max) out << o.x[i] << ' ' << o.p[i] << ' ' << o.p_exact[i] << '\n';
    }
    out << "\n\n";  // gnuplot data-set separator
  }
  return out.str();
}

void reject_quote(const std::string& path, const char* option) {
  if (path.find('\'') != std::string::npos || path.find('\n') != std::string::npos) {
    throw std::invalid_argument(std::string("nlde: ") + option + " path '" + path +
                                "' must not contain quotes or newlines (it goes into gnuplot)");
  }
}

// Renders the plot through the shared runner (core/gnuplot_runner.hpp) in a private folder and,
// on commit(), copies the PNG into an AtomicOutput: the target is resolved as every other
// output is (a symlink written through, a device or FIFO streamed and never renamed over, a
// directory refused; core::resolve_output), and the AtomicOutput is opened at construction, so
// an unwritable target fails before the solve. The data and the script are named after the
// target (TARGET.dat, TARGET.gp) and name their files relative to their folder: when gnuplot
// is missing or fails they are kept beside the target, where `gnuplot TARGET.gp` draws it.
class PlotOutput {
 public:
  explicit PlotOutput(const std::filesystem::path& target) : target_(target), png_(target) {}

  void render(const nlde::NldeResult& r, double x_max, double peak) {
    const std::string name = target_.filename().string();
    core::GnuplotJob job;
    job.script_name = name + ".gp";
    job.data = {{name + ".dat", plot_data(r, x_max)}};
    job.script = plot_script(name + ".dat", name, r, x_max, peak);
    job.outputs = {name};
    const std::string why = core::render_in(workspace_, job);
    if (why.empty()) {
      rendered_ = name;
      return;
    }
    std::string kept;
    try {
      kept = core::keep_gnuplot_sources(job, target_.parent_path());
    } catch (const std::exception& e) {
      kept = std::string("keeping the data and the script failed: ") + e.what();
    }
    throw std::ios_base::failure("--plot " + target_.string() + " not drawn: " + why + "; " + kept);
  }

  void commit() {
    png_.stream() << workspace_.read(rendered_);
    png_.commit();
  }

 private:
  std::filesystem::path target_;
  AtomicOutput png_;
  core::GnuplotWorkspace workspace_;
  std::string rendered_;
};

// Sizes beyond the machine are refused before anything is allocated (exit 2 with the
// estimate, nlde/memory_estimate.hpp) instead of growing until the process is killed.
void check_memory(const nlde::NldeProblem& problem, const nlde::SolverOptions& options) {
  constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
  const double needed = nlde::estimate_solve_memory(problem, options);
  const double available = dem::available_memory();
  if (!(needed <= available)) {
    char message[300];
    std::snprintf(message, sizeof message,
                  "nlde: --cells = %d: the solve needs about %.3g GiB of memory, more than the "
                  "%.3g GiB available",
                  problem.cells, needed / kGiB, available / kGiB);
    throw std::invalid_argument(message);
  }
}

void run_nlde(const NldeArgs& args) {
  if (!args.plot_path.empty()) reject_quote(args.plot_path, "--plot");
  NldeSetup setup = nlde_setup(args);
  // One line per mesh solved, on a terminal only (accuracy control may solve several).
  if (!args.quiet && ::isatty(STDERR_FILENO)) {
    setup.options.progress = [](const std::string& stage) {
      std::fprintf(stderr, "nlde: %s\n", stage.c_str());
    };
  }
  const nlde::NldeProblem& problem = setup.problem;
  const nlde::SolverOptions& options = setup.options;
  check_memory(problem, options);
  // Output files are opened (as temporaries) before the solve, so an unwritable path fails fast.
  std::optional<AtomicOutput> csv, json;
  std::optional<PlotOutput> plot;
  if (!args.csv_path.empty()) csv.emplace(args.csv_path);
  if (!args.json_path.empty()) json.emplace(args.json_path);
  if (!args.plot_path.empty()) plot.emplace(args.plot_path);

  const nlde::MeshSpec mesh = nlde::resolve_mesh(problem);
  const bool self_similar = nlde::uses_self_similar(problem);
  std::printf(
      "anomdiff nlde: dp/dt = D d2(p^nu)/dx2, nu = %.17g (q = %.17g), D = %.17g, "
      "mass = %.17g\n  t0 = %.17g, t = %.17g (%zu outputs), initial = %s, %s mode\n",
      problem.nu, nlde::q_from_nu(problem.nu), problem.D, problem.mass, problem.t0,
      problem.times.back(), problem.times.size(),
      args.profile_path.empty() ? args.initial.c_str() : args.profile_path.c_str(),
      self_similar ? "self-similar" : "physical");
  if (options.accuracy > 0.0) {
    std::printf(
        "  accuracy %.3g (L1 at t): mesh sequence, order, domain and tolerances chosen by the "
        "solver\n",
        options.accuracy);
  } else {
    std::printf(
        "  mesh = %s, cells = %d%s, half width = %.6g, sinh width = %.6g, order %d; rtol = "
        "%.3g, atol = %.3g\n",
        nlde::to_string(mesh.kind), mesh.cells, mesh.half_line ? " (half line)" : "",
        mesh.half_width, mesh.sinh_width, problem.order, options.rtol, options.atol);
  }
  const nlde::NldeResult r = nlde::solve(problem, options);
  // A finished solve is an answer only if its accuracy holds (nlde/accuracy_verdict.hpp):
  // exit 3 with the reason otherwise, and no output file.
  if (const std::string why = nlde::accuracy_shortfall(r); !why.empty()) {
    throw NumericalFailure("nlde: " + why);
  }
  const nlde::NldeOutput& last = r.outputs.back();
  std::string meshes;
  for (int n : r.mesh_cells) meshes += (meshes.empty() ? "" : ", ") + std::to_string(n);
  std::printf(
      "  solved: order %d on %d cells (%s mesh, half width %.6g); meshes solved: %s; rtol %.3g, "
      "atol <= %.3g\n",
      r.order, r.mesh.cells, nlde::to_string(r.mesh.kind), r.mesh.half_width, meshes.c_str(),
      r.rtol, r.atol);
  if (std::isfinite(r.error_estimate)) {
    std::printf("  estimated L1 error %.3e (%s)\n", r.error_estimate,
                r.error_estimate_basis.c_str());
  }
  std::printf(
      "  t = %.6g: L1 error %.3e%s, Linf error %.3e, mass %.17g (relative change %.2e)\n"
      "  gamma measured %.8f, exact 2/(3-q) = %.8f\n"
      "  CVODE: %ld steps, %ld rhs evals, %ld Jacobians, %ld error-test fails, %ld "
      "convergence fails; %.3f s\n",
      last.t, last.error_l1,
      r.exact_known ? " (achieved)" : " (to the source solution of equal mass)", last.error_linf,
      last.mass, last.mass / r.mass_initial - 1, r.gamma_measured, r.gamma_exact, r.stats.steps,
      r.stats.rhs_evals, r.stats.jacobian_evals, r.stats.error_test_fails,
      r.stats.nonlinear_conv_fails, r.wall_seconds);

  if (csv) {
    auto& s = csv->stream();
    s << "t,x,p,p_exact\n";
    for (const auto& o : r.outputs) {
      for (std::size_t i = 0; i < o.x.size(); ++i) {
        s << o.t << ',' << o.x[i] << ',' << o.p[i] << ',' << o.p_exact[i] << '\n';
      }
    }
  }
  if (json) {
    nlohmann::json j = nlde_json(r);
    j["provenance"] = provenance(kNldeUnits);
    json->stream() << j.dump(2) << '\n';
  }
  if (plot) {
    // Plot range: where the numerical or exact profile exceeds 1e-6 of the peak (the front
    // for nu > 1; six decades of the algebraic tail for nu < 1).
    const double peak = *std::max_element(last.p_exact.begin(), last.p_exact.end());
    double x_max = 0.0;
    for (std::size_t i = 0; i < last.x.size(); ++i) {
      if (last.p_exact[i] > 1e-6 * peak || last.p[i] > 1e-6 * peak) {
        x_max = std::max(x_max, std::abs(last.x[i]) + last.width[i]);
      }
    }
    double top = peak;
    for (const auto& o : r.outputs) top = std::max(top, *std::max_element(o.p.begin(), o.p.end()));
    plot->render(r, 1.05 * x_max, top);
  }
  if (csv) csv->commit();
  if (json) json->commit();
  if (plot) plot->commit();
}

}  // namespace

void add_nlde_command(CLI::App& app) {
  auto a = std::make_shared<NldeArgs>();
  CLI::App* cmd = app.add_subcommand("nlde", kNldeHelp);
  cmd->add_option("--nu", a->problem.nu, "exponent nu > 0 (q = 2 - nu)")->capture_default_str();
  cmd->add_option("--D", a->problem.D, "diffusivity D > 0")->capture_default_str();
  cmd->add_option("--t0", a->problem.t0, "initial time (since the point source) > 0")
      ->capture_default_str();
  cmd->add_option("--t", a->t, "final time > t0")->capture_default_str();
  cmd->add_option("--mass", a->problem.mass, "mass of the exact solution / Gaussian start")
      ->capture_default_str();
  cmd->add_option("--cells", a->problem.cells, "finite-volume cells (>= 3)")->capture_default_str();
  cmd->add_option("--mesh", a->mesh, "uniform|sinh (default: sinh for nu < 1, else uniform)");
  cmd->add_option("--mode", a->mode,
                  "auto|physical|self-similar (auto: self-similar for exact initial data)")
      ->capture_default_str();
  cmd->add_flag("--self-similar", a->self_similar, "the same as --mode self-similar");
  cmd->add_option("--accuracy", a->accuracy,
                  "target L1 error at t: the solver picks meshes, order, domain and tolerances "
                  "and reports its error estimate (rtol, atol and cells are then ignored); "
                  "default 1e-6 unless --cells, --rtol, --atol or --order is given");
  cmd->add_option("--order", a->problem.order,
                  "spatial order 2, or 4 (Richardson on cells and 2 cells; nu <= 1)")
      ->capture_default_str();
  cmd->add_flag("--gamma", a->gamma,
                "choose the domain for <x^2> too (gamma to 1e-3 for 1/3 < nu < 1; wider)");
  cmd->add_flag("--half-line", a->problem.half_line, "solve on x >= 0 with symmetry at 0");
  cmd->add_option("--initial", a->initial, "exact|gaussian")->capture_default_str();
  cmd->add_option("--rtol", a->rtol, "CVODE relative tolerance")->capture_default_str();
  cmd->add_option("--atol", a->atol, "CVODE absolute tolerance")->capture_default_str();
  cmd->add_option("--times", a->times, "output times t1,t2,... (each in (t0, t])");
  cmd->add_option("--profile", a->profile_path, "initial profile file: two columns x p");
  cmd->add_option("--csv", a->csv_path, "write t,x,p,p_exact to this CSV file");
  cmd->add_option("--json", a->json_path, "write the summary as JSON to this file");
  cmd->add_option("--plot", a->plot_path,
                  "render numerical vs exact (semi-log) over the residual p - p_exact to this PNG");
  cmd->add_flag("--quiet", a->quiet, "no progress lines on stderr (shown on a terminal)");
  cmd->callback([a, cmd] {
    const bool fixed = cmd->count("--cells") + cmd->count("--rtol") + cmd->count("--atol") +
                           cmd->count("--order") >
                       0;
    if (cmd->count("--accuracy") == 0) a->accuracy = fixed ? 0.0 : kDefaultAccuracy;
    run_nlde(*a);
  });
}

}  // namespace anomdiff::cli
