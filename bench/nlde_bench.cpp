// Work-precision and cost-growth benchmark of the NLDE method-of-lines solver (nlde/), against
// an independent scipy peer (bench/peers/nlde_scipy.py: solve_ivp LSODA and BDF with the banded
// Jacobian) on the same semi-discretisation, mesh, initial data and tolerances, in one run.
//
//   nlde_bench workprecision [--quick] [--python /usr/bin/python3] [--peer PATH]
//   nlde_bench scaling [--max-cells N]
//
// workprecision: nu = 0.5, 2, 3; D = 1, t0 = 1, T = 1000; half line with symmetry, the
// default domain of NldeProblem; rtol = 1e-9 (time error far below the space error). For each
// nu and N it prints our wall time and L1 error against the exact cell averages, the peer's,
// and the ratio of CPU times (the errors agree: same discretisation). Only the time
// integration is timed on both sides, in CPU seconds (robust on a shared machine).
// scaling: nu = 0.5, t0 = 1 -> T = 10, N = 1e3 ... 1e6: steps and time per step against N.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "nlde/barenblatt.hpp"
#include "nlde/grid.hpp"
#include "nlde/mol_solver.hpp"
#include "nlde/nlde_problem.hpp"

namespace {

using namespace anomdiff::nlde;

struct Case {
  Grid grid;
  MolEquation equation;
  std::vector<double> p0, exact_T, atol;
  double t0, T;
};

Case make_case(double nu, int cells, double T) {
  NldeProblem p;
  p.nu = nu;
  p.t0 = 1.0;
  p.times = {T};
  p.cells = cells;
  p.half_line = true;
  p.mode = SolveMode::physical;  // the same x-space scheme as the peer
  p.moment_bias = 1e-6;          // the domain this benchmark's figures were taken on
  const MeshSpec spec = resolve_mesh(p);
  Case c{make_grid(spec), {}, {}, {}, {}, p.t0, T};
  c.equation.nu = nu;
  c.equation.D = p.D;
  const Barenblatt b(nu, p.D, p.mass);
  const auto f = c.grid.faces();
  for (int i = 0; i < c.grid.cells(); ++i) {
    c.p0.push_back(cell_average(b, f[i], f[i + 1], p.t0));
    c.exact_T.push_back(cell_average(b, f[i], f[i + 1], T));
  }
  return c;
}

// atol as solve() sets it (nlde/mol_solver.hpp, scale_atol_by_exact): relative in the tails
// of fast diffusion, 1e-14 otherwise.
void set_atol(Case& c, double rtol) {
  constexpr double kAtol = 1e-14;
  for (int i = 0; i < c.grid.cells(); ++i) {
    const double smallest = std::min(c.p0[i], c.exact_T[i]);
    c.atol.push_back(c.equation.nu < 1.0 && smallest > 0.0
                         ? std::max(1e-300, std::min(kAtol, rtol * smallest))
                         : kAtol);
  }
}

double l1_error(const Case& c, const std::vector<double>& p) {
  double s = 0.0;
  for (int i = 0; i < c.grid.cells(); ++i) s += c.grid.widths()[i] * std::abs(p[i] - c.exact_T[i]);
  return 2.0 * s;  // half line
}

// CPU time of this process: the machine running the benchmark may be shared, and CPU time
// is what both sides spend on the same work (the peer reports its own process_time()).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Run {
  double cpu = NAN;
  double wall = NAN;
  double error = NAN;
  long steps = 0, rhs = 0;
  bool ok = false;
};

Run run_ours(const Case& c, double rtol) {
  SolverOptions o;
  o.rtol = rtol;
  o.atol_vector = c.atol;
  const std::vector<double> t_out = {c.T};
  const double cpu0 = cpu_seconds();
  const MolSolution s = integrate(c.equation, c.grid, c.p0, c.t0, t_out, o);
  Run r;
  r.cpu = cpu_seconds() - cpu0;
  r.ok = s.status == SolveStatus::success;
  r.wall = s.wall_seconds;
  if (r.ok) r.error = l1_error(c, s.profiles.back());
  r.steps = s.stats.steps;
  r.rhs = s.stats.rhs_evals;
  return r;
}

Run run_peer(const Case& c,
             double rtol,
             const std::string& method,
             const std::string& python,
             const std::string& peer) {
  const std::string in = "/tmp/nlde_bench_in." + std::to_string(getpid()) + ".txt";
  const std::string out = "/tmp/nlde_bench_out." + std::to_string(getpid()) + ".txt";
  const std::string log = "/tmp/nlde_bench_log." + std::to_string(getpid()) + ".txt";
  {
    std::ofstream f(in);
    f.precision(17);
    f << c.equation.nu << ' ' << c.equation.D << ' ' << c.t0 << ' ' << c.T << ' ' << rtol << ' '
      << method << '\n'
      << c.grid.cells() << '\n';
    for (double v : c.grid.faces()) f << v << '\n';
    for (double v : c.p0) f << v << '\n';
    for (double v : c.atol) f << v << '\n';
  }
  Run r;
  const std::string cmd = python + " " + peer + " " + in + " " + out + " > " + log;
  const int rc = std::system(cmd.c_str());
  std::ifstream l(log);
  long njev = 0, nlu = 0;
  if (rc == 0 && (l >> r.wall >> r.cpu >> r.rhs >> njev >> nlu)) {
    std::ifstream o(out);
    std::vector<double> p;
    for (double v; o >> v;) p.push_back(v);
    r.ok = static_cast<int>(p.size()) == c.grid.cells();
    if (r.ok) r.error = l1_error(c, p);
  }
  std::remove(in.c_str());
  std::remove(out.c_str());
  std::remove(log.c_str());
  return r;
}

int workprecision(bool quick, const std::string& python, const std::string& peer) {
  constexpr double kRtol = 1e-9;
  constexpr double kT = 1000.0;
  const std::vector<int> meshes =
      quick ? std::vector<int>{100} : std::vector<int>{400, 800, 1600, 3200};
  std::printf(
      "# work-precision: D = 1, t0 = 1, T = %g, half line, rtol = %g, vector atol\n"
      "# times are CPU seconds of the integration only; ratio = peer / ours\n",
      quick ? 10.0 : kT, kRtol);
  std::printf("%4s %6s | %10s %10s %7s | %10s %10s %8s | %10s %10s %8s\n", "nu", "N", "ours_s",
              "ours_L1", "steps", "lsoda_s", "lsoda_L1", "ratio", "bdf_s", "bdf_L1", "ratio");
  for (double nu : {0.5, 2.0, 3.0}) {
    double time_to_1e6 = NAN;
    for (int n : meshes) {
      Case c = make_case(nu, n, quick ? 10.0 : kT);
      set_atol(c, kRtol);
      const Run ours = run_ours(c, kRtol);
      // The peer only where it matters for the numbers (N = 400 and 3200) or in quick.
      const bool with_peer = quick || n == 400 || n == 3200;
      const Run lsoda = with_peer ? run_peer(c, kRtol, "LSODA", python, peer) : Run{};
      const Run bdf = with_peer ? run_peer(c, kRtol, "BDF", python, peer) : Run{};
      std::printf("%4.1f %6d | %10.4f %10.3e %7ld | %10.4f %10.3e %8.1f | %10.4f %10.3e %8.1f\n",
                  nu, n, ours.cpu, ours.error, ours.steps, lsoda.cpu, lsoda.error,
                  lsoda.cpu / ours.cpu, bdf.cpu, bdf.error, bdf.cpu / ours.cpu);
      std::fflush(stdout);
      if (std::isnan(time_to_1e6) && ours.error <= 1e-6) time_to_1e6 = ours.cpu;
    }
    std::printf("# nu = %.1f: our CPU time to reach L1 <= 1e-6: %s\n", nu,
                std::isnan(time_to_1e6) ? "not reached on these meshes"
                                        : (std::to_string(time_to_1e6) + " s").c_str());
  }
  return 0;
}

int scaling(int max_cells) {
  std::printf("# cost growth: nu = 0.5, D = 1, t0 = 1 -> T = 10, half line, rtol = 1e-6\n");
  std::printf("%9s %7s %9s %12s %14s %12s\n", "N", "steps", "rhs", "cpu_s", "s_per_step",
              "ns_per_cell_step");
  for (int n = 1000; n <= max_cells; n *= 10) {
    Case c = make_case(0.5, n, 10.0);
    set_atol(c, 1e-6);
    const Run r = run_ours(c, 1e-6);
    std::printf("%9d %7ld %9ld %12.4f %14.3e %12.1f\n", n, r.steps, r.rhs, r.wall, r.wall / r.steps,
                1e9 * r.wall / r.steps / n);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "workprecision";
  bool quick = false;
  std::string python = "/usr/bin/python3";
  std::string peer = "bench/peers/nlde_scipy.py";
  int max_cells = 1000000;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--python" && i + 1 < argc) {
      python = argv[++i];
    } else if (a == "--peer" && i + 1 < argc) {
      peer = argv[++i];
    } else if (a == "--max-cells" && i + 1 < argc) {
      max_cells = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "nlde_bench: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (mode == "workprecision") return workprecision(quick, python, peer);
  if (mode == "scaling") return scaling(max_cells);
  std::fprintf(stderr, "nlde_bench: mode must be workprecision or scaling, not '%s'\n",
               mode.c_str());
  return 2;
}
