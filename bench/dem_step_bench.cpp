// Quick, anomdiff-only timing of the discharge steps (the inner loop of bench/dem_silo_bench),
// started from the LAMMPS data file that dem_silo_bench writes (WORKDIR/silo.data: the prepared
// silo, outlet open, every number printed with 17 digits, so the state is read back exactly),
// with a hash of the final state so that a change of the force loop can be checked to leave the
// trajectory bit-identical. Grains below y = -2 d are removed (dem_silo_bench: no reinsertion).
//   dem_step_bench SILO_DATA [STEPS] [THREADS...]
// ORDER=height renumbers the mobile grains by height (y, then x) once, after reading: what a
// spatial sort of the storage would give each thread (its own horizontal slab of the silo and
// of the arrays), for measuring how much of the two-thread time is cache lines moving between
// the cores (bench/core_to_core_latency.cpp measures one such move). It changes the order of
// the force sums, hence the state hash.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "dem/pair_pass.hpp"
#include "dem/system.hpp"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
         1e-6 * u.ru_stime.tv_usec;
}

// FNV-1a over the bytes of every state array: equal hashes mean bit-identical states.
struct Hash {
  std::uint64_t h = 1469598103934665603ULL;
  template <class T>
  void add(const std::vector<T>& v) {
    const auto* b = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t k = 0; k < v.size() * sizeof(T); ++k) {
      h ^= b[k];
      h *= 1099511628211ULL;
    }
  }
};

// Atoms (id type diameter density x y z) and Velocities (id vx vy vz wx wy wz) of the data
// file: type 1 = mobile grain, type 2 = wall grain.
bool read_data(const char* path, anomdiff::dem::System& s) {
  std::ifstream in(path);
  std::string line;
  int section = 0;
  std::vector<int> mobile_of_atom;
  while (std::getline(in, line)) {
    if (line.rfind("Atoms", 0) == 0) {
      section = 1;
      continue;
    }
    if (line.rfind("Velocities", 0) == 0) {
      section = 2;
      continue;
    }
    std::istringstream row(line);
    if (section == 1) {
      long id;
      int type;
      double d, rho, x, y, z;
      if (!(row >> id >> type >> d >> rho >> x >> y >> z)) continue;
      if (static_cast<long>(mobile_of_atom.size()) < id) mobile_of_atom.resize(id, -1);
      if (type == 1) {
        mobile_of_atom[id - 1] = static_cast<int>(s.particles.size());
        s.particles.add(x, y, 0.5 * d, 1.0, id);
      } else {
        s.walls.add(x, y, 0.5 * d, anomdiff::dem::WallGroup::kBottom);
      }
    } else if (section == 2) {
      long id;
      double vx, vy, vz, wx, wy, wz;
      if (!(row >> id >> vx >> vy >> vz >> wx >> wy >> wz)) continue;
      const int i = id <= static_cast<long>(mobile_of_atom.size()) ? mobile_of_atom[id - 1] : -1;
      if (i < 0) continue;
      s.particles.vx[i] = vx;
      s.particles.vy[i] = vy;
      s.particles.omega[i] = wz;
    }
  }
  return s.particles.size() > 0;
}

// The mobile grains in the order of their height (y, then x), with their velocities and ids.
void order_by_height(anomdiff::dem::Particles& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p.y[a] != p.y[b] ? p.y[a] < p.y[b] : p.x[a] < p.x[b];
  });
  anomdiff::dem::Particles sorted;
  for (std::size_t i : order) {
    sorted.add(p.x[i], p.y[i], p.radius[i], 1.0, p.id[i]);
    sorted.vx.back() = p.vx[i];
    sorted.vy.back() = p.vy[i];
    sorted.omega.back() = p.omega[i];
  }
  p = std::move(sorted);
}

struct Timing {
  double wall_rate = 0.0, cpu_rate = 0.0;  // particle-steps per second
  std::size_t grains = 0, pairs = 0, contacts = 0;
  long builds = 0;
  std::uint64_t hash = 0;
};

// STEPS discharge steps of the silo in SILO_DATA on `threads` threads.
bool time_steps(const char* silo_data, long steps, int threads, Timing& out) {
  constexpr double kExitY = -2.0;  // [d] dem_silo_bench: the box face of the LAMMPS deck
  omp_set_num_threads(threads);
  anomdiff::dem::System sys;
  if (const char* skin = std::getenv("SKIN"))
    sys.list = anomdiff::dem::NeighborList(std::atof(skin));
  if (!read_data(silo_data, sys)) return false;
  if (const char* order = std::getenv("ORDER"); order && std::string(order) == "height") {
    order_by_height(sys.particles);
  }
  sys.refresh_forces();
  auto& p = sys.particles;
  double grain_steps = 0.0;
  const long builds0 = sys.list.builds();
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) {
    grain_steps += static_cast<double>(p.size());
    sys.drift();
    for (std::size_t i = 0; i < p.size();) {
      if (p.y[i] < kExitY) {
        p.swap_remove(i);
        sys.grains_changed();
      } else {
        ++i;
      }
    }
    sys.kick(/*then_drift=*/s + 1 < steps);  // the grains are read after the last step
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - c0;
  Hash h;
  h.add(p.x);
  h.add(p.y);
  h.add(p.vx);
  h.add(p.vy);
  h.add(p.omega);
  h.add(p.fx);
  h.add(p.fy);
  h.add(p.torque);
  h.add(p.id);
  out = {grain_steps / wall,
         grain_steps / cpu,
         p.size(),
         sys.list.pair_count(),
         sys.list.mobile_pairs(p, 0.0).size(),
         sys.list.builds() - builds0,
         h.h};
  return true;
}

// PAIR_TARGET=all: every dispatch target this CPU runs, one thread each, side by side.
int compare_targets(const char* silo_data, long steps) {
  std::printf(
      "| pair pass target | particle-steps/s (1 thread) | vs scalar | state hash |\n"
      "|---|---|---|---|\n");
  std::vector<std::pair<std::string, Timing>> rows;
  for (const std::int64_t t : anomdiff::dem::pair_pass_targets()) {
    anomdiff::dem::force_pair_pass_target(t);
    Timing timing;
    if (!time_steps(silo_data, steps, 1, timing)) return 2;
    rows.emplace_back(anomdiff::dem::pair_pass_target(), timing);
  }
  anomdiff::dem::force_pair_pass_target(0);
  const Timing& scalar = rows.back().second;  // the last target is the scalar fallback
  bool same = true;
  for (const auto& [name, timing] : rows) {
    same = same && timing.hash == scalar.hash;
    std::printf("| %s | %.4g | %.2f | %016llx |\n", name.c_str(), timing.wall_rate,
                timing.wall_rate / scalar.wall_rate, static_cast<unsigned long long>(timing.hash));
  }
  std::printf("state hashes %s across the targets\n", same ? "equal" : "DIFFER");
  return same ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SILO_DATA [STEPS] [THREADS...]\n", argv[0]);
    return 2;
  }
  const long steps = argc > 2 ? std::atol(argv[2]) : 4000;
  std::vector<int> threads;
  for (int k = 3; k < argc; ++k) threads.push_back(std::atoi(argv[k]));
  if (threads.empty()) threads = {1, 2};
  // PAIR_TARGET=AVX2 (or SSE4, SCALAR, ...): the vector pair pass on that dispatch target;
  // PAIR_TARGET=all: every target side by side.
  const char* want = std::getenv("PAIR_TARGET");
  if (want && std::string(want) == "all") return compare_targets(argv[1], steps);
  if (want) {
    for (const std::int64_t t : anomdiff::dem::pair_pass_targets()) {
      anomdiff::dem::force_pair_pass_target(t);
      if (anomdiff::dem::pair_pass_target() == want) break;
      anomdiff::dem::force_pair_pass_target(0);
    }
  }
  std::fprintf(stderr, "pair pass on %s\n", anomdiff::dem::pair_pass_target().c_str());
  for (int t : threads) {
    Timing r;
    if (!time_steps(argv[1], steps, t, r)) {
      std::fprintf(stderr, "%s: no grains read\n", argv[1]);
      return 2;
    }
    std::printf(
        "threads %d: %ld steps, %zu grains left, %.4g particle-steps/s wall, %.4g per CPU-s, "
        "%ld list builds, %zu pairs in the list of which %zu in contact, state hash %016llx\n",
        t, steps, r.grains, r.wall_rate, r.cpu_rate, r.builds, r.pairs, r.contacts,
        static_cast<unsigned long long>(r.hash));
  }
  return 0;
}
