// Work-precision benchmark of the NLDE solver (nlde/) against what a user writes with scipy
// (bench/peers/nlde_scipy.py: solve_ivp LSODA, BDF and Radau with the banded / sparse
// tridiagonal Jacobian), and the cost growth of one integration with N.
//
//   nlde_bench workprecision [--quick] [--nu 0.5,1,2,3] [--python /usr/bin/python3]
//                            [--peer PATH] [--plot PNG]
//   nlde_bench scaling [--max-cells N]
//
// workprecision: nu = 0.5, 1, 2, 3; D = 1, t0 = 1, T = 1000, exact initial data, half line
// (both sides). L1 is always against the exact cell averages at T, on each side's own mesh.
//  * anomdiff: solve() with SolverOptions::accuracy = EPS swept (it picks the mode, meshes,
//    order, domain and tolerances; nlde/nlde_solve.hpp); CPU time of the whole solve(), the
//    best of 3 (it includes computing the exact averages for the reported error).
//  * scipy: physical variables on the mesh a user writes (the physical default of
//    NldeProblem: sinh mesh for nu < 1, uniform otherwise, tail-mass / front domain), N swept,
//    rtol in {1e-5, 1e-7, 1e-9} with atol = 1e-3 rtol (relative in the tails for nu < 1); CPU
//    time of the solve_ivp call alone (no start-up, no import), one run.
// For every scipy point it prints the ratio (scipy CPU) / (our least CPU reaching an L1 <= the
// scipy L1), and the goals: nu = 0.5 at L1 <= 2.3e-6 (>= 30x), nu = 2 and 3 at the L1
// of scipy's N = 800 runs (>= 100x; the smallest ratio over methods and rtol). The
// work-precision diagram (L1 against CPU seconds, one panel per nu) goes to --plot via gnuplot.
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
#include "nlde/nlde_solve.hpp"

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
  p.mode = SolveMode::kPhysical;  // the mesh a user writes in x: the physical default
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
  r.ok = s.status == SolveStatus::kSuccess;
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

struct Point {
  double nu = 0.0;
  std::string who;       // "anomdiff", "LSODA", "BDF", "Radau"
  int cells = 0;         // scipy: its mesh; anomdiff: the mesh returned
  double setting = 0.0;  // scipy: rtol; anomdiff: the accuracy asked
  double cpu = NAN;
  double l1 = NAN;
  long steps = 0;
  std::string note;  // anomdiff: the meshes solved
};

Point run_anomdiff(double nu, double eps, double T) {
  NldeProblem p;
  p.nu = nu;
  p.t0 = 1.0;
  p.times = {T};
  p.half_line = true;
  SolverOptions o;
  o.accuracy = eps;
  o.max_cells = 1 << 16;
  Point best;
  best.nu = nu;
  best.who = "anomdiff";
  best.setting = eps;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const double cpu0 = cpu_seconds();
    const NldeResult r = solve(p, o);
    const double cpu = cpu_seconds() - cpu0;
    if (r.status != SolveStatus::kSuccess) {
      best.note = r.message;
      return best;
    }
    if (std::isnan(best.cpu) || cpu < best.cpu) best.cpu = cpu;
    best.l1 = r.outputs.back().error_l1;
    best.cells = r.mesh.cells;
    best.steps = r.stats.steps;
    best.note.clear();
    for (int n : r.mesh_cells) best.note += (best.note.empty() ? "" : "+") + std::to_string(n);
  }
  return best;
}

// A user's absolute tolerance: 1e-3 rtol (the peak is O(0.1)), relative in the algebraic tails
// of fast diffusion (else the tails are noise and the L1 of the wide domain suffers).
void set_user_atol(Case& c, double rtol) {
  c.atol.clear();
  for (int i = 0; i < c.grid.cells(); ++i) {
    const double absolute = 1e-3 * rtol;
    const double smallest = std::min(c.p0[i], c.exact_T[i]);
    c.atol.push_back(c.equation.nu < 1.0 && smallest > 0.0
                         ? std::max(1e-300, std::min(absolute, rtol * smallest))
                         : absolute);
  }
}

// Our least CPU time reaching an L1 <= target (NaN when no run does).
double our_time_at(const std::vector<Point>& ours, double target) {
  double best = NAN;
  for (const Point& p : ours) {
    if (p.l1 <= target && (std::isnan(best) || p.cpu < best)) best = p.cpu;
  }
  return best;
}

void write_plot(const std::vector<Point>& points, const std::string& png) {
  const std::string data = png + ".dat";
  const std::string script = png + ".gp";
  const std::vector<std::string> series = {"anomdiff", "LSODA", "BDF", "Radau"};
  std::vector<double> nus;  // the exponents run, in order (an empty panel makes gnuplot fail)
  for (const Point& p : points) {
    if (std::find(nus.begin(), nus.end(), p.nu) == nus.end()) nus.push_back(p.nu);
  }
  if (nus.empty()) return;
  {
    std::ofstream f(data);
    f.precision(8);
    for (double nu : nus) {
      for (const std::string& who : series) {
        std::vector<const Point*> sel;
        for (const Point& p : points) {
          if (p.nu == nu && p.who == who && std::isfinite(p.l1) && std::isfinite(p.cpu))
            sel.push_back(&p);
        }
        // Ours as a curve along the accuracy sweep; scipy's runs (meshes x rtol) as points.
        std::sort(sel.begin(), sel.end(),
                  [](const Point* a, const Point* b) { return a->setting > b->setting; });
        f << "# nu = " << nu << " " << who << "\n";
        for (const Point* p : sel) f << p->l1 << ' ' << p->cpu << '\n';
        if (sel.empty()) f << "NaN NaN\n";
        f << "\n\n";
      }
    }
  }
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size 1400,1000 enhanced font 'sans,11'\n"
      << "set output '" << png << "'\n"
      << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid\n"
      << "set xlabel 'L1 error at T = 1000 (exact cell averages)'\n"
      << "set ylabel 'CPU seconds'\nset key top right\n"
      << "set multiplot layout " << (nus.size() + 1) / 2 << ","
      << std::min<std::size_t>(2, nus.size())
      << " title 'dp/dt = (p^{/Symbol n})_{xx}, t_0 = 1, T = 1000: "
         "anomdiff --accuracy sweep vs scipy solve\\_ivp'\n";
    int block = 0;
    for (double nu : nus) {
      g << "set title '{/Symbol n} = " << nu << "'\nplot ";
      for (std::size_t k = 0; k < series.size(); ++k, ++block) {
        if (k > 0) g << ", ";
        g << "'" << data << "' index " << block << " using 1:2 with "
          << (k == 0 ? "linespoints lw 2" : "points ps 1.2") << " pt " << 5 + 2 * k << " title '"
          << series[k] << (k == 0 ? " (--accuracy sweep)" : "") << "'";
      }
      g << "\n";
    }
    g << "unset multiplot\n";
  }
  const std::string command = "gnuplot '" + script + "'";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "nlde_bench: gnuplot failed on %s\n", script.c_str());
  } else {
    std::printf("# work-precision diagram: %s (data %s)\n", png.c_str(), data.c_str());
  }
}

int workprecision(bool quick,
                  const std::string& python,
                  const std::string& peer,
                  const std::string& png,
                  const std::vector<double>& nus) {
  constexpr double kT = 1000.0;
  const std::vector<double> epsilons =
      quick ? std::vector<double>{1e-4, 1e-6}
            : std::vector<double>{1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 1e-8};
  const std::vector<double> rtols =
      quick ? std::vector<double>{1e-7} : std::vector<double>{1e-5, 1e-7, 1e-9};
  std::printf(
      "# work-precision: D = 1, t0 = 1, T = %g, half line, exact initial data; CPU seconds;\n"
      "# ratio = scipy CPU / our least CPU reaching an L1 <= scipy's\n",
      kT);
  std::vector<Point> points;
  struct Goal {
    double nu;
    double ratio;
    double l1;
    double scipy_cpu;
    double ours_cpu;
    std::string scipy_run;
  };
  std::vector<Goal> goals;
  for (double nu : nus) {
    std::vector<Point> ours;
    std::printf("%4s %-9s %9s %9s %10s %10s %7s  %s\n", "nu", "who", "setting", "cells", "cpu_s",
                "L1", "steps", "meshes");
    for (double eps : epsilons) {
      const Point p = run_anomdiff(nu, eps, kT);
      std::printf("%4.1f %-9s %9.1e %9d %10.5f %10.3e %7ld  %s\n", nu, p.who.c_str(), eps, p.cells,
                  p.cpu, p.l1, p.steps, p.note.c_str());
      std::fflush(stdout);
      if (std::isfinite(p.l1)) ours.push_back(p);
    }
    points.insert(points.end(), ours.begin(), ours.end());
    const std::vector<int> meshes = quick      ? std::vector<int>{200, 400}
                                    : nu > 1.0 ? std::vector<int>{200, 400, 800, 1600}
                                               : std::vector<int>{400, 800, 1600, 3200};
    std::printf("%4s %-9s %9s %9s %10s %10s %7s  %s\n", "nu", "scipy", "rtol", "cells", "cpu_s",
                "L1", "nfev", "ratio at equal L1");
    for (const std::string method : {"LSODA", "BDF", "Radau"}) {
      double last_cpu = 0.0;
      for (int n : meshes) {
        // A peer run that took over 60 s on the previous mesh is not repeated on a finer one.
        if (last_cpu > 60.0) break;
        for (double rtol : rtols) {
          Case c = make_case(nu, n, kT);
          set_user_atol(c, rtol);
          const Run r = run_peer(c, rtol, method, python, peer);
          Point p;
          p.nu = nu;
          p.who = method;
          p.cells = n;
          p.setting = rtol;
          p.cpu = r.ok ? r.cpu : NAN;
          p.l1 = r.ok ? r.error : NAN;
          p.steps = r.rhs;
          last_cpu = std::max(last_cpu, r.ok ? r.cpu : 0.0);
          const double t_ours = our_time_at(ours, p.l1);
          const double ratio = p.cpu / t_ours;
          std::printf("%4.1f %-9s %9.1e %9d %10.5f %10.3e %7ld  %s\n", nu, method.c_str(), rtol, n,
                      p.cpu, p.l1, p.steps,
                      !r.ok                ? "scipy failed"
                      : std::isnan(t_ours) ? "not reached by our sweep"
                                           : (std::to_string(ratio) + "x").c_str());
          std::fflush(stdout);
          if (r.ok) points.push_back(p);
          if (nu > 1.0 && n == 800 && std::isfinite(ratio) &&
              (goals.empty() || goals.back().nu != nu || ratio < goals.back().ratio)) {
            if (!goals.empty() && goals.back().nu == nu) goals.pop_back();
            goals.push_back(
                {nu, ratio, p.l1, p.cpu, t_ours, method + " N = 800 rtol " + std::to_string(rtol)});
          }
        }
      }
    }
    if (nu == 0.5) {
      constexpr double kTarget = 2.3e-6;  // the issue's: scipy LSODA N = 3200 reached 2.29e-6
      double scipy_best = NAN;
      std::string run;
      for (const Point& p : points) {
        if (p.nu == nu && p.who != "anomdiff" && p.l1 <= kTarget &&
            (std::isnan(scipy_best) || p.cpu < scipy_best)) {
          scipy_best = p.cpu;
          run = p.who + " N = " + std::to_string(p.cells) + " rtol " + std::to_string(p.setting);
        }
      }
      goals.push_back({nu, scipy_best / our_time_at(ours, kTarget), kTarget, scipy_best,
                       our_time_at(ours, kTarget), run.empty() ? "none reached" : run});
    }
  }
  std::printf("\n# goals (issue 12): ratio = scipy CPU / anomdiff CPU at equal L1\n");
  std::printf("%4s %10s %12s %12s %9s %7s  %s\n", "nu", "L1", "scipy_cpu_s", "ours_cpu_s", "ratio",
              "goal", "scipy run");
  for (const Goal& g : goals) {
    std::printf("%4.1f %10.3e %12.5f %12.5f %9.1f %7s  %s\n", g.nu, g.l1, g.scipy_cpu, g.ours_cpu,
                g.ratio, g.nu == 0.5 ? ">= 30" : ">= 100", g.scipy_run.c_str());
  }
  if (!png.empty()) write_plot(points, png);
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
  std::string png = "nlde_workprecision.png";
  std::vector<double> nus = {0.5, 1.0, 2.0, 3.0};
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--python" && i + 1 < argc) {
      python = argv[++i];
    } else if (a == "--peer" && i + 1 < argc) {
      peer = argv[++i];
    } else if (a == "--nu" && i + 1 < argc) {
      nus.clear();
      const std::string list = argv[++i];
      for (std::size_t at = 0; at < list.size();) {
        const std::size_t comma = std::min(list.find(',', at), list.size());
        nus.push_back(std::atof(list.substr(at, comma - at).c_str()));
        at = comma + 1;
      }
    } else if (a == "--plot" && i + 1 < argc) {
      png = argv[++i];
    } else if (a == "--max-cells" && i + 1 < argc) {
      max_cells = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "nlde_bench: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (mode == "workprecision") return workprecision(quick, python, peer, png, nus);
  if (mode == "scaling") return scaling(max_cells);
  std::fprintf(stderr, "nlde_bench: mode must be workprecision or scaling, not '%s'\n",
               mode.c_str());
  return 2;
}
