// Particle-steps per second in the discharge phase of the seed paper's silo (default 5000
// grains, 50 d wide, 11 d orifice), anomdiff with 1 and 2 threads against LAMMPS
// (pair_style granular, bench/peers/dem_silo.lmp) with 1 and 2 MPI ranks, on the same settled
// state, model, dt and duration; and the flow rate from both codes over [T/4, T].
//   dem_silo_bench PEERS_DIR WORKDIR [GRAINS] [ORIFICE] [TIME] [SEED] [PREP_CAP]
// The preparation (lattice, hopper, settling: minutes for 5000 grains) is cached in WORKDIR.
// Both codes drop the grains that leave (no reinsertion) so that they do the same work.
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/cache_line_round_trip.hpp"
#include "dem/checkpoint.hpp"
#include "dem/config_json.hpp"
#include "dem/pair_pass.hpp"
#include "dem/run_silo.hpp"
#include "dem/simulation.hpp"

namespace fs = std::filesystem;
using anomdiff::dem::Checkpoint;
using anomdiff::dem::SiloConfig;
using anomdiff::dem::SiloSimulation;

namespace {

struct Result {
  std::string code;
  int cores;
  double psteps_per_s, flow, flow_err, wall;
  double grain_steps = 0.0;
  double cpu = 0.0;  // CPU seconds of all threads/ranks: robust to other load on the machine
};

double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
         1e-6 * u.ru_stime.tv_usec;
}

SiloSimulation::State prepare(const SiloConfig& c, const fs::path& cache) {
  if (std::ifstream in(cache, std::ios::binary); in) {
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    if (auto ck = anomdiff::dem::deserialize(bytes)) {
      std::fprintf(stderr, "bench: using the prepared silo in %s\n", cache.c_str());
      return ck->simulation;
    }
  }
  std::fprintf(stderr, "bench: preparing the silo (lattice, hopper, settling) ...\n");
  omp_set_num_threads(1);  // robust on a shared machine; the timed runs below set their own
  SiloSimulation sim(c);
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.phase() == anomdiff::dem::Phase::kPreparation) {
    sim.step();
    if (sim.steps() % 80000 == 0) {
      std::fprintf(stderr, "bench:   t = %.0f tau, KE/N = %.3g\n", sim.time(),
                   sim.system().kinetic_energy() / c.silo.grains);
    }
  }
  std::fprintf(stderr, "bench: opened at t = %.2f tau (settled: %s) after %.0f s\n", sim.time(),
               sim.settled() ? "yes" : "no (cap)",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  Checkpoint ck;
  ck.config_json = anomdiff::dem::config_json_text(c);
  ck.simulation = sim.state();
  std::ofstream(cache, std::ios::binary) << anomdiff::dem::serialize(ck);
  return ck.simulation;
}

void write_lammps_data(const SiloConfig& c,
                       const SiloSimulation::State& s,
                       double top,
                       const fs::path& path) {
  std::ofstream out(path);
  out.precision(17);
  const auto& p = s.particles;
  const auto& w = s.walls;
  out << "anomdiff settled silo, outlet open (bench/dem_silo_bench.cpp)\n\n"
      << p.size() + w.size() << " atoms\n2 atom types\n\n"
      << -0.5 * c.silo.width - 2.0 << ' ' << 0.5 * c.silo.width + 2.0 << " xlo xhi\n"
      << -c.protocol.exit_depth << ' ' << top + 5.0 << " ylo yhi\n-0.5 0.5 zlo zhi\n\n"
      << "Atoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    out << i + 1 << " 1 " << 2 * p.radius[i] << " 1 " << p.x[i] << ' ' << p.y[i] << " 0\n";
  }
  for (std::size_t k = 0; k < w.size(); ++k) {
    out << p.size() + k + 1 << " 2 " << 2 * w.radius[k] << " 1 " << w.x[k] << ' ' << w.y[k]
        << " 0\n";
  }
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    out << i + 1 << ' ' << p.vx[i] << ' ' << p.vy[i] << " 0 0 0 " << p.omega[i] << '\n';
  }
  for (std::size_t k = 0; k < w.size(); ++k) out << p.size() + k + 1 << " 0 0 0 0 0 0\n";
}

Result run_ours(const SiloConfig& c, const SiloSimulation::State& s, int threads) {
  omp_set_num_threads(threads);
  SiloSimulation sim(c);
  sim.restore(s);
  double grain_steps = 0.0;
  const double c0 = cpu_seconds(RUSAGE_SELF);
  const auto t0 = std::chrono::steady_clock::now();
  while (!sim.finished()) {
    grain_steps += static_cast<double>(sim.system().particles.size());
    sim.step(/*observed=*/false);  // only the exits are read, after the run
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double T = sim.discharge_time();
  // Exit times relative to the opening: the same estimator as run_silo's summary.
  const auto fr = anomdiff::dem::flow_rate(sim.exit_times(), 0.25 * T, T);
  Result r{"anomdiff", threads, grain_steps / wall, fr.rate, fr.error, wall};
  r.cpu = cpu_seconds(RUSAGE_SELF) - c0;
  r.grain_steps = grain_steps;
  return r;
}

Result run_lammps(const fs::path& peers,
                  const fs::path& work,
                  const SiloConfig& c,
                  std::size_t mobile,
                  std::size_t walls,
                  int ranks) {
  const double dt = c.integrator.dt, T = c.protocol.discharge_time;
  const long steps = std::lround(T / dt), every = std::lround(0.05 / dt);
  const fs::path log = work / ("lammps_np" + std::to_string(ranks) + ".log");
  std::ostringstream cmd;
  cmd << "cd '" << work.string() << "' && mpirun --allow-run-as-root --oversubscribe -np " << ranks
      << " lmp -in '" << (peers / "dem_silo.lmp").string() << "' -var data silo.data -var steps "
      << steps << " -var every " << every << " -log '" << log.string() << "' -screen none";
  const double c0 = cpu_seconds(RUSAGE_CHILDREN);
  const auto t0 = std::chrono::steady_clock::now();
  if (std::system(cmd.str().c_str()) != 0) {
    std::fprintf(stderr, "bench: LAMMPS failed: %s\n", cmd.str().c_str());
    return {"LAMMPS", ranks, 0, 0, 0, 0};
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds(RUSAGE_CHILDREN) - c0;  // mpirun and its lmp ranks
  // Thermo rows "step atoms" and "Loop time of X on P procs for S steps with M atoms".
  std::ifstream in(log);
  std::string line;
  std::vector<double> times, exits;
  double loop = 0.0;
  bool thermo = false;
  while (std::getline(in, line)) {
    if (line.rfind("Loop time of", 0) == 0) {
      std::sscanf(line.c_str(), "Loop time of %lf", &loop);
      thermo = false;
    }
    long step, atoms;
    if (thermo && std::sscanf(line.c_str(), "%ld %ld", &step, &atoms) == 2) {
      times.push_back(step * dt);
      exits.push_back(static_cast<double>(mobile + walls) - static_cast<double>(atoms));
    }
    if (line.find("Step") != std::string::npos && line.find("Atoms") != std::string::npos) {
      thermo = true;
    }
  }
  // Mean number of mobile grains x steps / loop time; exits from the atom count.
  double grain_steps = 0.0;
  for (std::size_t k = 1; k < times.size(); ++k) {
    grain_steps += (static_cast<double>(mobile) - 0.5 * (exits[k] + exits[k - 1])) * every;
  }
  // Reconstruct exit times at thermo resolution for the shared estimator.
  std::vector<double> exit_times;
  for (std::size_t k = 1; k < times.size(); ++k) {
    for (long n = std::lround(exits[k - 1]); n < std::lround(exits[k]); ++n) {
      exit_times.push_back(times[k]);
    }
  }
  const auto fr = anomdiff::dem::flow_rate(exit_times, 0.25 * T, T);
  (void)wall;
  Result r{"LAMMPS", ranks, loop > 0 ? grain_steps / loop : 0.0, fr.rate, fr.error, loop};
  r.cpu = cpu;
  r.grain_steps = grain_steps;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: %s PEERS_DIR WORKDIR [GRAINS] [ORIFICE] [TIME] [SEED] [PREP_CAP]\n",
                 argv[0]);
    return 2;
  }
  const fs::path peers = fs::absolute(argv[1]), work = fs::absolute(argv[2]);
  fs::create_directories(work);
  SiloConfig c;
  c.silo.grains = argc > 3 ? std::atoi(argv[3]) : 5000;
  c.silo.orifice = argc > 4 ? std::atof(argv[4]) : 11.0;
  c.protocol.discharge_time = argc > 5 ? std::atof(argv[5]) : 4.0;
  c.protocol.seed = argc > 6 ? std::strtoull(argv[6], nullptr, 10) : 1;
  c.protocol.reinsert = false;  // LAMMPS drops the grains that leave: the same work
  // Bench only: a bounded preparation (the discharge from the same state is what is timed).
  c.protocol.max_preparation_time = argc > 7 ? std::atof(argv[7]) : 150.0;
  char cache[128];
  std::snprintf(cache, sizeof cache, "prepared_N%d_D%g_seed%llu.bin", c.silo.grains, c.silo.orifice,
                static_cast<unsigned long long>(c.protocol.seed));
  const SiloSimulation::State s = prepare(c, work / cache);
  const SiloSimulation probe(c);
  write_lammps_data(c, s, probe.geometry().top_y, work / "silo.data");

  // The machine's state around the two-thread run: where the host put the two vCPUs
  // (bench/cache_line_round_trip.hpp) decides much of what a second thread gains.
  std::optional<double> round_trip[2];
  std::vector<Result> results;
  for (int threads : {1, 2}) {
    if (threads == 2) round_trip[0] = anomdiff::bench::cache_line_round_trip_ns(0, 1, 50000);
    results.push_back(run_ours(c, s, threads));
    if (threads == 2) round_trip[1] = anomdiff::bench::cache_line_round_trip_ns(0, 1, 50000);
    std::fprintf(stderr, "bench: anomdiff %d thread(s): %.3g particle-steps/s\n", threads,
                 results.back().psteps_per_s);
  }
  for (int ranks : {1, 2}) {
    results.push_back(run_lammps(peers, work, c, s.particles.size(), s.walls.size(), ranks));
    std::fprintf(stderr, "bench: LAMMPS %d rank(s): %.3g particle-steps/s\n", ranks,
                 results.back().psteps_per_s);
  }
  std::printf(
      "silo discharge: %d grains, orifice %.3g d, width %.3g d, %.3g tau (%ld steps of "
      "dt = %g), same settled state\n",
      c.silo.grains, c.silo.orifice, c.silo.width, c.protocol.discharge_time,
      std::lround(c.protocol.discharge_time / c.integrator.dt), c.integrator.dt);
  const char* wait = std::getenv("OMP_WAIT_POLICY");
  std::printf(
      "(OMP_WAIT_POLICY=%s; CPU time sums every thread or rank, for LAMMPS including "
      "start-up and mpirun)\n",
      wait ? wait : "unset");
  std::printf(
      "| code | cores | particle-steps/s (wall) | loop time [s] | CPU time [s] | "
      "particle-steps per CPU-second | flow rate [grains/tau] over [T/4, T] |\n"
      "|---|---|---|---|---|---|---|\n");
  for (const Result& r : results) {
    std::printf("| %s | %d | %.4g | %.2f | %.2f | %.4g | %.2f +- %.2f |\n", r.code.c_str(), r.cores,
                r.psteps_per_s, r.wall, r.cpu, r.cpu > 0 ? r.grain_steps / r.cpu : 0.0, r.flow,
                r.flow_err);
  }
  for (int k = 0; k < 2; ++k) {
    const double ratio = results[2 + k].psteps_per_s > 0
                             ? results[k].psteps_per_s / results[2 + k].psteps_per_s
                             : 0.0;
    const double cpu_ratio = results[k].cpu > 0 && results[2 + k].cpu > 0
                                 ? (results[k].grain_steps / results[k].cpu) /
                                       (results[2 + k].grain_steps / results[2 + k].cpu)
                                 : 0.0;
    std::printf(
        "speed-up anomdiff / LAMMPS at %d core(s): %.2f wall, %.2f per CPU-second "
        "(goal >= 5)\n",
        k + 1, ratio, cpu_ratio);
  }
  std::printf("anomdiff 2 threads / 1 thread: %.2f wall (goal >= 1.6); pair pass on %s\n",
              results[0].psteps_per_s > 0 ? results[1].psteps_per_s / results[0].psteps_per_s : 0.0,
              anomdiff::dem::pair_pass_target().c_str());
  if (round_trip[0] && round_trip[1]) {
    std::printf(
        "cache-line round trip between CPUs 0 and 1: %.0f ns before the 2-thread run, %.0f ns "
        "after (~90 ns: the vCPUs share a core complex of the host; 200-300 ns: they do not, "
        "and a second thread gains little: docs/dem.md)\n",
        *round_trip[0], *round_trip[1]);
  }
  const double diff = results[0].flow - results[2].flow;
  const double err = std::hypot(results[0].flow_err, results[2].flow_err);
  std::printf("flow rate difference anomdiff - LAMMPS (1 core): %.2f +- %.2f (%.1f sigma)\n", diff,
              err, err > 0 ? std::fabs(diff) / err : 0.0);
  return 0;
}
