// Whole-run verification of anomdiff's silo against LAMMPS on the same protocol (issue §4):
// for each seed, a pile prepared by each code from the same initial state (anomdiff's lattice
// with its Gaussian velocities, hopper and lid), then for each orifice a discharge with
// reinsertion, measured by the same definitions (dem/free_surface.hpp, dem/run_silo.hpp
// flow_rate, dem/flow_intermittency.hpp) on both codes' outputs.
//   dem_silo_compare PEERS_DIR WORKDIR [GRAINS=5000] [TIME=40] [SEEDS=2] [ORIFICES=3.8,11,16]
//                    [--only anomdiff|lammps|lammps-piles|table] [--width W]
//                    [--lammps-from-pile | --lammps-own-seeds K]
// Every step is resumable: a step whose result file exists in WORKDIR is skipped, so two
// processes (--only anomdiff, --only lammps) can share the machine's two cores and a last call
// without --only writes WORKDIR/compare.md. --lammps-from-pile starts LAMMPS from anomdiff's
// pile instead of its own preparation (then the packing fractions agree by construction);
// --lammps-own-seeds K does so for the seeds above K only (LAMMPS's preparation of 5000 grains
// is slow); --only lammps-piles converts the finished anomdiff piles of those seeds.
// Decks: bench/peers/dem_silo_protocol{,_prepare,_model}.lmp, dem_silo_grain.mol;
// docs/dem_lammps.md "Whole-run verification".
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "dem/checkpoint.hpp"
#include "dem/config_json.hpp"
#include "dem/flow_intermittency.hpp"
#include "dem/free_surface.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/pile.hpp"
#include "dem/run_silo.hpp"
#include "dem/simulation.hpp"

namespace fs = std::filesystem;
namespace dem = anomdiff::dem;

namespace {

constexpr double kPackingMargin = 5.0;  // [d] bulk region margin (as summary.json's "pile")
constexpr double kFrameDt = 0.5;        // [tau] LAMMPS dump interval; both codes sampled on it
constexpr long kChunkSteps = 80;        // LAMMPS steps between exit checks (0.01 tau)
constexpr double kPauseGaps = 10.0;     // a pause is a gap longer than this many mean gaps
constexpr double kFanoBins[3] = {0.5, 1.0, 2.0};  // [tau]

struct Options {
  fs::path peers, work;
  int grains = 5000;
  double time = 40.0;
  int seeds = 2;
  std::vector<double> orifices = {3.8, 11.0, 16.0};
  std::string only;  // "", "anomdiff", "lammps" or "table"
  double width = 50.0;
  // Seeds <= this get LAMMPS's own preparation, the others start LAMMPS from anomdiff's pile.
  int lammps_own_seeds = 1 << 30;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// WORKDIR/timing.txt collects the wall time of every step (appended: reruns add lines).
void log_time(const Options& o, const std::string& what, double seconds) {
  std::ofstream(o.work / "timing.txt", std::ios::app) << what << ' ' << seconds << '\n';
  std::fprintf(stderr, "compare: %s took %.1f s\n", what.c_str(), seconds);
}

std::string tag(double orifice) {
  char s[32];
  std::snprintf(s, sizeof s, "D%g", orifice);
  return s;
}

// An exclusive lock on `path` (flock: released when the process and the children that inherit
// it end, even by a kill), so that several workers can share WORKDIR: each step is done by
// whoever gets it. Non-blocking unless `wait` (a step that needs another's result).
class StepLock {
 public:
  explicit StepLock(const fs::path& path, bool wait = false)
      : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
    held_ = fd_ >= 0 && ::flock(fd_, wait ? LOCK_EX : LOCK_EX | LOCK_NB) == 0;
    if (!held_) std::fprintf(stderr, "compare: %s is busy (another worker)\n", path.c_str());
  }
  ~StepLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  StepLock(const StepLock&) = delete;
  StepLock& operator=(const StepLock&) = delete;
  explicit operator bool() const { return held_; }

 private:
  int fd_;
  bool held_ = false;
};

fs::path seed_dir(const Options& o, int seed) { return o.work / ("seed" + std::to_string(seed)); }

dem::SiloConfig make_config(const Options& o, int seed, double orifice) {
  dem::SiloConfig c;
  c.silo.grains = o.grains;
  c.silo.width = o.width;
  c.silo.orifice = orifice;
  c.protocol.seed = static_cast<std::uint64_t>(seed);
  c.protocol.discharge_time = o.time;
  c.protocol.reinsert = true;
  c.output.png = false;
  c.output.lammps_dump = false;
  c.output.threads = 1;
  c.output.quiet = true;
  return c;
}

// ---------------------------------------------------------------- anomdiff

fs::path pile_path(const Options& o, int seed) { return seed_dir(o, seed) / "anomdiff_pile.bin"; }

// wait: block while another worker prepares it (LAMMPS needs the pile to start from it).
void ensure_pile(const Options& o, int seed, bool wait = false) {
  const fs::path pile = pile_path(o, seed);
  if (fs::exists(pile)) return;
  const StepLock lock(pile.string() + ".lock", wait);
  if (!lock || fs::exists(pile)) return;
  const auto t0 = Clock::now();
  const dem::PileSummary r = dem::prepare_pile(make_config(o, seed, o.orifices.front()), pile);
  std::ofstream(seed_dir(o, seed) / "anomdiff_pile.json") << dem::pile_json_text(r);
  log_time(o, "anomdiff pile seed " + std::to_string(seed), seconds_since(t0));
}

fs::path anomdiff_dir(const Options& o, int seed, double d) {
  return seed_dir(o, seed) / ("anomdiff_" + tag(d));
}

void run_anomdiff(const Options& o, int seed, double d) {
  const fs::path dir = anomdiff_dir(o, seed, d);
  if (fs::exists(dir / "summary.json")) return;
  const StepLock lock(dir.string() + ".lock");
  if (!lock || fs::exists(dir / "summary.json")) return;
  if (fs::exists(dir / "failed.txt")) return;
  fs::remove_all(dir);  // an interrupted run: start it again (run_silo refuses a used dir)
  const auto t0 = Clock::now();
  try {
    dem::run_silo(make_config(o, seed, d), {dir, false, pile_path(o, seed)});
  } catch (const std::invalid_argument&) {
    throw;  // bad settings or a refused pile (another code version): nothing was run
  } catch (const std::exception& e) {  // a run that failed is a result: reported, not retried
    std::fprintf(stderr, "compare: %s\n", e.what());
    fs::create_directories(dir);
    std::ofstream(dir / "failed.txt") << e.what() << '\n';
    log_time(o, "anomdiff discharge FAILED seed " + std::to_string(seed) + " " + tag(d),
             seconds_since(t0));
    return;
  }
  log_time(o, "anomdiff discharge seed " + std::to_string(seed) + " " + tag(d), seconds_since(t0));
}

// ---------------------------------------------------------------- LAMMPS

// Atom types of the data files: 1 mobile, 2 walls kept for every orifice, 3 hopper and lid,
// 4 + b the floor grains first removed by the b-th smallest orifice (the deck deletes the
// types 3 to open_hi = 4 + b).
int wall_type(const dem::WallGrains& w, std::size_t k, const std::vector<double>& orifices) {
  if (w.group[k] == dem::WallGroup::kHopper || w.group[k] == dem::WallGroup::kPlug) return 3;
  if (w.group[k] != dem::WallGroup::kBottom) return 2;
  for (std::size_t b = 0; b < orifices.size(); ++b) {
    // The rule of SiloSimulation::open_outlet: the grain reaches into |x| < D/2.
    if (std::abs(w.x[k]) - w.radius[k] < 0.5 * orifices[b] - 1e-9) return 4 + static_cast<int>(b);
  }
  return 2;
}

void write_lammps_data(const dem::SiloConfig& c,
                       const dem::Particles& p,
                       const dem::WallGrains& w,
                       double top,
                       const std::vector<double>& orifices,
                       const fs::path& path) {
  std::ofstream out(path);
  out.precision(17);
  out << "anomdiff silo for LAMMPS (bench/dem_silo_compare.cpp)\n\n"
      << p.size() + w.size() << " atoms\n"
      << 3 + orifices.size() << " atom types\n\n"
      << -0.5 * c.silo.width - 2.0 << ' ' << 0.5 * c.silo.width + 2.0 << " xlo xhi\n"
      << -c.protocol.exit_depth - 4.0 << ' ' << top + 5.0 << " ylo yhi\n-0.5 0.5 zlo zhi\n\n"
      << "Atoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    out << i + 1 << " 1 " << 2 * p.radius[i] << " 1 " << p.x[i] << ' ' << p.y[i] << " 0\n";
  }
  for (std::size_t k = 0; k < w.size(); ++k) {
    out << p.size() + k + 1 << ' ' << wall_type(w, k, orifices) << ' ' << 2 * w.radius[k] << " 1 "
        << w.x[k] << ' ' << w.y[k] << " 0\n";
  }
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    out << i + 1 << ' ' << p.vx[i] << ' ' << p.vy[i] << " 0 0 0 " << p.omega[i] << '\n';
  }
  for (std::size_t k = 0; k < w.size(); ++k) out << p.size() + k + 1 << " 0 0 0 0 0 0\n";
}

// Runs lmp (one process: the two cores are shared with anomdiff's runs) in dir.
void run_lmp(const fs::path& dir, const fs::path& deck, const std::string& vars) {
  const std::string cmd = "cd '" + dir.string() + "' && lmp -in '" + deck.string() + "' " + vars +
                          " -log log.lammps -screen none";
  if (std::system(cmd.c_str()) != 0) {
    throw std::runtime_error("LAMMPS failed (see " + (dir / "log.lammps").string() + "): " + cmd);
  }
}

fs::path lammps_pile(const Options& o, int seed) { return seed_dir(o, seed) / "lammps_pile.data"; }

// A deck that ran to its end: the log's last line is LAMMPS's "Total wall time".
bool ran_to_end(const fs::path& dir) {
  std::ifstream log(dir / "log.lammps");
  std::string line, last;
  while (std::getline(log, line)) {
    if (!line.empty()) last = line;
  }
  return last.rfind("Total wall time", 0) == 0;
}

bool finished_preparation(const fs::path& dir) {
  return fs::exists(dir / "prepare.txt") && fs::exists(dir / "pile.data") && ran_to_end(dir);
}

bool lammps_prepares(const Options& o, int seed) { return seed <= o.lammps_own_seeds; }

// LAMMPS's own preparation from anomdiff's t = 0 state, or anomdiff's pile converted (a seed
// above --lammps-own-seeds); only the former leaves lammps_prepare/prepare.txt.
void ensure_lammps_pile(const Options& o, int seed) {
  const fs::path pile = lammps_pile(o, seed), dir = seed_dir(o, seed) / "lammps_prepare";
  if (fs::exists(pile)) return;
  const StepLock lock(pile.string() + ".lock");
  if (!lock || fs::exists(pile)) return;
  const dem::SiloConfig c = make_config(o, seed, o.orifices.front());
  const dem::SiloSimulation sim(c);
  const double top = sim.geometry().top_y;
  if (!lammps_prepares(o, seed)) {
    const dem::Checkpoint ck = dem::read_pile(pile_path(o, seed), c);
    write_lammps_data(c, ck.simulation.particles, ck.simulation.walls, top, o.orifices,
                      pile.string() + ".tmp");
    fs::rename(pile.string() + ".tmp", pile);
    return;
  }
  if (finished_preparation(dir)) {  // lmp ended but its caller did not get to adopt the pile
    fs::copy_file(dir / "pile.data", pile.string() + ".tmp", fs::copy_options::overwrite_existing);
    fs::rename(pile.string() + ".tmp", pile);
    return;
  }
  fs::remove_all(dir);
  fs::create_directories(dir);
  const dem::SiloSimulation::State s = sim.state();
  write_lammps_data(c, s.particles, s.walls, top, o.orifices, dir / "initial.data");
  std::ostringstream v;
  v.precision(17);
  v << "-var data initial.data -var model '" << (o.peers / "dem_silo_protocol_model.lmp").string()
    << "' -var ysettle " << sim.geometry().hopper_y - 1.0 << " -var keset "
    << c.protocol.settle_ke_per_grain << " -var capsteps "
    << std::lround(c.protocol.max_preparation_time / c.integrator.dt)
    << " -var out pile.data -var info prepare.txt";
  const auto t0 = Clock::now();
  run_lmp(dir, o.peers / "dem_silo_protocol_prepare.lmp", v.str());
  fs::copy_file(dir / "pile.data", pile.string() + ".tmp", fs::copy_options::overwrite_existing);
  fs::rename(pile.string() + ".tmp", pile);  // the marker that the preparation is complete
  log_time(o, "LAMMPS pile seed " + std::to_string(seed), seconds_since(t0));
}

fs::path lammps_dir(const Options& o, int seed, double d) {
  return seed_dir(o, seed) / ("lammps_" + tag(d));
}

void run_lammps(const Options& o, int seed, double d) {
  const fs::path dir = lammps_dir(o, seed, d);
  if (fs::exists(dir / "done")) return;
  const StepLock lock(dir.string() + ".lock");
  if (!lock || fs::exists(dir / "done") || fs::exists(dir / "failed.txt")) return;
  if (ran_to_end(dir)) {  // lmp finished but the worker that started it did not record it
    std::ofstream(dir / "done") << "adopted\n";
    return;
  }
  fs::remove_all(dir);
  fs::create_directories(dir);
  const dem::SiloConfig c = make_config(o, seed, d);
  const dem::SiloSimulation sim(c);
  const auto band = std::find_if(o.orifices.begin(), o.orifices.end(),
                                 [&](double x) { return std::abs(x - d) < 1e-9; }) -
                    o.orifices.begin();
  std::ostringstream v;
  v.precision(17);
  v << "-var data '" << lammps_pile(o, seed).string() << "' -var model '"
    << (o.peers / "dem_silo_protocol_model.lmp").string() << "' -var mol '"
    << (o.peers / "dem_silo_grain.mol").string() << "' -var open_hi " << 4 + band << " -var exit_y "
    << -c.protocol.exit_depth << " -var xins " << 0.5 * c.silo.width - 0.5 << " -var ytop "
    << sim.geometry().top_y << " -var chunk " << kChunkSteps << " -var nchunks "
    << std::lround(o.time / c.integrator.dt / kChunkSteps) << " -var dump_every "
    << std::lround(kFrameDt / c.integrator.dt)
    << " -var dump dump.txt -var exits exits.txt -var seed " << 1000 * seed + 17 * band + 1;
  const auto t0 = Clock::now();
  try {
    run_lmp(dir, o.peers / "dem_silo_protocol.lmp", v.str());
  } catch (const std::exception& e) {  // a result too: reported in the table, not retried
    std::fprintf(stderr, "compare: %s\n", e.what());
    std::ofstream(dir / "failed.txt") << e.what() << '\n';
    return;
  }
  std::ofstream(dir / "done") << seconds_since(t0) << '\n';
  log_time(o, "LAMMPS discharge seed " + std::to_string(seed) + " " + tag(d), seconds_since(t0));
}

// ---------------------------------------------------------------- measures

struct Surface {
  double t = 0.0, fill = 0.0;
  long airborne = 0;
};

struct Measures {
  dem::FlowRate flow;
  double packing = 0.0, fill0 = 0.0, fill_min = 0.0, fill_max = 0.0, change = 0.0;
  double airborne_fraction = 0.0;
  double fano[3] = {0, 0, 0};
  double longest_gap = 0.0;
  long long_gaps = 0, gaps = 0;
  std::string failed;                   // non-empty: the run failed with this message (failed.txt)
  long grains_min = 0, grains_max = 0;  // LAMMPS frames: mobile grains (must be constant)
  double mass_min = 1.0, mass_max = 1.0;
};

bool on_frame_grid(double t) { return std::abs(t / kFrameDt - std::round(t / kFrameDt)) < 1e-6; }

void surface_measures(const std::vector<Surface>& s, long grains, Measures& m) {
  m.fill0 = m.fill_min = m.fill_max = s.front().fill;
  long airborne = 0;
  for (const Surface& x : s) {
    m.fill_min = std::min(m.fill_min, x.fill);
    m.fill_max = std::max(m.fill_max, x.fill);
    airborne = std::max(airborne, x.airborne);
  }
  m.change = std::max(m.fill0 - m.fill_min, m.fill_max - m.fill0) / m.fill0;
  m.airborne_fraction = static_cast<double>(airborne) / static_cast<double>(grains);
}

// Flow rate over [T/4, T], Fano factors, the longest gap and the gaps > 10 mean gaps.
void exit_measures(const std::vector<double>& exits, double T, Measures& m) {
  m.flow = dem::flow_rate(exits, 0.25 * T, T);
  const dem::Intermittency base = dem::flow_intermittency(exits, 0.25 * T, T, 1.0, 1.0);
  const double pause = base.mean_gap > 0 ? kPauseGaps * base.mean_gap : T;
  for (int k = 0; k < 3; ++k) {
    const dem::Intermittency f = dem::flow_intermittency(exits, 0.25 * T, T, kFanoBins[k], pause);
    m.fano[k] = f.fano_factor;
    m.longest_gap = f.longest_gap;
    m.long_gaps = f.pauses;
  }
  m.gaps = std::max(0L, base.exits - 1);
}

// The message of a failed run, or "" (the run's directory has no failed.txt).
std::string failure(const fs::path& dir) {
  std::ifstream in(dir / "failed.txt");
  std::string msg;
  std::getline(in, msg);
  return in || !msg.empty() ? (msg.empty() ? "failed" : msg) : "";
}

Measures anomdiff_measures(const Options& o, int seed, double d) {
  const fs::path dir = anomdiff_dir(o, seed, d);
  Measures m;
  m.failed = failure(dir);
  if (!m.failed.empty()) return m;
  exit_measures(dem::read_exit_times(dir / "exits.csv"), o.time, m);
  std::ifstream sj(dir / "summary.json");
  m.packing = nlohmann::json::parse(sj)["pile"]["packing_fraction_at_opening"].get<double>();
  std::ifstream in(dir / "surface.csv");
  std::string line;
  std::getline(in, line);  // t,fill_height,airborne,in_flight,max_speed
  std::vector<Surface> s;
  while (std::getline(in, line)) {
    Surface x;
    if (std::sscanf(line.c_str(), "%lf,%lf,%ld", &x.t, &x.fill, &x.airborne) == 3 &&
        on_frame_grid(x.t)) {
      s.push_back(x);
    }
  }
  surface_measures(s, o.grains, m);
  m.grains_min = m.grains_max = o.grains;
  return m;
}

// One LAMMPS dump frame as anomdiff's containers: type 1 mobile, the rest fixed walls.
struct Frame {
  double t = 0.0;
  dem::Particles p;
  dem::WallGrains w;
  double mass_min = 1.0, mass_max = 1.0;
};

// Reads the next "ITEM: TIMESTEP" frame of a custom dump "id type x y vx vy radius mass".
bool read_frame(std::istream& in, double dt, Frame& f) {
  std::string line;
  if (!std::getline(in, line) || line.rfind("ITEM: TIMESTEP", 0) != 0) return false;
  long step = 0, n = 0;
  in >> step;
  std::getline(in, line);
  std::getline(in, line);  // ITEM: NUMBER OF ATOMS
  in >> n;
  std::getline(in, line);
  for (int k = 0; k < 5; ++k) std::getline(in, line);  // box bounds (4 lines), ITEM: ATOMS
  f = Frame{};
  f.t = static_cast<double>(step) * dt;
  f.mass_min = 1e300;
  f.mass_max = -1e300;
  for (long k = 0; k < n; ++k) {
    long id = 0;
    int type = 0;
    double x, y, vx, vy, r, mass;
    in >> id >> type >> x >> y >> vx >> vy >> r >> mass;
    if (type == 1) {
      f.p.add(x, y, r, 1.0, id);
      f.p.vx.back() = vx;
      f.p.vy.back() = vy;
      f.mass_min = std::min(f.mass_min, mass);
      f.mass_max = std::max(f.mass_max, mass);
    } else {
      // The floor row lies below y = 0; the pile is what touches it (dem::pile_grains).
      f.w.add(x, y, r, y < 0.0 ? dem::WallGroup::kBottom : dem::WallGroup::kSide);
    }
  }
  std::getline(in, line);
  return static_cast<bool>(in);
}

Surface frame_surface(const Frame& f, double width) {
  dem::NeighborList list(0.25);
  list.build(f.p, f.w);
  // LAMMPS does not say which grains were just deposited: none is excluded from the pile.
  const dem::FreeSurface s =
      dem::free_surface(f.p, dem::pile_grains(f.p, f.w, list, {}), width, dem::kSurfaceColumn);
  return {f.t, s.fill_height, s.airborne};
}

Measures lammps_measures(const Options& o, int seed, double d) {
  const fs::path dir = lammps_dir(o, seed, d);
  Measures m;
  m.failed = failure(dir);
  if (!m.failed.empty()) return m;
  std::vector<double> exits;
  std::ifstream ex(dir / "exits.txt");
  for (double t = 0; ex >> t;) {
    long n = 0;
    ex >> n;
    exits.insert(exits.end(), static_cast<std::size_t>(n), t);
  }
  exit_measures(exits, o.time, m);
  std::ifstream in(dir / "dump.txt");
  std::vector<Surface> s;
  m.grains_min = 1L << 40;
  m.mass_min = 1e300;
  m.mass_max = -1e300;
  const double dt = dem::IntegratorParams{}.dt;
  for (Frame f; read_frame(in, dt, f);) {
    if (!s.empty() && std::abs(f.t - s.back().t) < 1e-9) continue;  // a run's setup repeats it
    s.push_back(frame_surface(f, o.width));
    if (s.size() == 1) {
      m.packing = dem::bulk_packing_fraction(f.p, o.width, s.front().fill, kPackingMargin);
    }
    m.grains_min = std::min(m.grains_min, static_cast<long>(f.p.size()));
    m.grains_max = std::max(m.grains_max, static_cast<long>(f.p.size()));
    m.mass_min = std::min(m.mass_min, f.mass_min);
    m.mass_max = std::max(m.mass_max, f.mass_max);
  }
  if (s.empty()) throw std::runtime_error((dir / "dump.txt").string() + ": no frames");
  surface_measures(s, o.grains, m);
  return m;
}

// ---------------------------------------------------------------- table

// "mean ± standard error across seeds (seed values)" of one quantity.
std::vector<Measures> completed(const std::vector<Measures>& all) {
  std::vector<Measures> ok;
  for (const Measures& m : all) {
    if (m.failed.empty()) ok.push_back(m);
  }
  return ok;
}

// Over the completed runs; a failed seed shows as "failed" among the per-seed values.
std::string cell(const std::vector<Measures>& all,
                 const std::function<double(const Measures&)>& get,
                 const char* fmt) {
  const std::vector<Measures> ms = completed(all);
  if (ms.empty()) return "run failed";
  double sum = 0.0, sq = 0.0;
  for (const Measures& m : ms) sum += get(m);
  const double n = static_cast<double>(ms.size()), mean = sum / n;
  for (const Measures& m : ms) sq += (get(m) - mean) * (get(m) - mean);
  const double se = ms.size() > 1 ? std::sqrt(sq / (n - 1) / n) : 0.0;
  auto num = [&](double x) {
    char b[64];
    std::snprintf(b, sizeof b, fmt, x);
    return std::string(b);
  };
  std::string s = num(mean) + " ± " + num(se) + " (";
  for (std::size_t k = 0; k < all.size(); ++k) {
    s += (k ? ", " : "") + (all[k].failed.empty() ? num(get(all[k])) : std::string("failed"));
  }
  return s + ")";
}

// The flow rate of the seed mean with the batch-means errors combined, sqrt(sum s_i^2)/n.
std::pair<double, double> mean_flow(const std::vector<Measures>& all) {
  const std::vector<Measures> ms = completed(all);
  double w = 0.0, e2 = 0.0;
  for (const Measures& m : ms) {
    w += m.flow.rate;
    e2 += m.flow.error * m.flow.error;
  }
  const double n = static_cast<double>(ms.size());
  return {w / n, std::sqrt(e2) / n};
}

struct Row {
  double orifice;
  std::vector<Measures> ours, theirs;
};

// Returns the number of orifices whose flow rates disagree (z > 3) or could not be compared.
int flow_table(std::ostream& out, const std::vector<Row>& rows) {
  int disagreements = 0;
  out << "### Flow rate W over [T/4, T] [grains/tau]\n\n"
      << "| D [d] | anomdiff W ± σ | LAMMPS W ± σ | W_a − W_L | z | verdict | per seed: "
         "W_a ± σ, W_L ± σ, z |\n|---|---|---|---|---|---|---|\n";
  char b[256];
  for (const Row& r : rows) {
    const auto [wa, ea] = mean_flow(r.ours);
    const auto [wl, el] = mean_flow(r.theirs);
    const double sig = std::hypot(ea, el), z = sig > 0 ? std::abs(wa - wl) / sig : 0.0;
    const bool both = !completed(r.ours).empty() && !completed(r.theirs).empty();
    std::string seeds;
    for (std::size_t k = 0; k < r.ours.size(); ++k) {
      if (!r.ours[k].failed.empty() || !r.theirs[k].failed.empty()) {
        seeds += std::string(k ? "; " : "") + "failed (" +
                 (r.ours[k].failed.empty() ? "LAMMPS" : "anomdiff") + ")";
        continue;
      }
      const dem::FlowRate &a = r.ours[k].flow, &l = r.theirs[k].flow;
      const double s = std::hypot(a.error, l.error);
      std::snprintf(b, sizeof b, "%s%.2f ± %.2f, %.2f ± %.2f, %.1f", k ? "; " : "", a.rate, a.error,
                    l.rate, l.error, s > 0 ? std::abs(a.rate - l.rate) / s : 0.0);
      seeds += b;
    }
    if (!both || z > 3.0) ++disagreements;
    std::snprintf(b, sizeof b, "| %g | %.2f ± %.2f | %.2f ± %.2f | %+.2f | %.2f | %s | %s |\n",
                  r.orifice, wa, ea, wl, el, wa - wl, z,
                  !both      ? "n/a (run failed)"
                  : z <= 3.0 ? "agree"
                             : "DISAGREE",
                  seeds.c_str());
    out << b;
  }
  out << "\nσ of a code: batch-means standard error (8 blocks) of each seed, combined over the "
         "seeds as sqrt(Σσ²)/n; z = |W_a − W_L| / sqrt(σ_a² + σ_L²), agree when z ≤ 3.\n\n";
  return disagreements;
}

void pile_table(std::ostream& out, const std::vector<Row>& rows) {
  out << "### Pile: packing, fill height, airborne grains (mean ± s.e. across seeds "
         "(per seed))\n\n"
      << "| D [d] | code | packing fraction at opening | fill height at opening [d] | fill min "
         "[d] | fill max [d] | max relative change | max airborne fraction | mobile grains "
         "and masses (min–max) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    for (int c = 0; c < 2; ++c) {
      const std::vector<Measures> ms = completed(c == 0 ? r.ours : r.theirs);
      const std::vector<Measures>& all = c == 0 ? r.ours : r.theirs;
      if (ms.empty()) {
        out << "| " << r.orifice << " | " << (c == 0 ? "anomdiff" : "LAMMPS")
            << " | run failed | | | | | | |\n";
        continue;
      }
      long gmin = ms.front().grains_min, gmax = ms.front().grains_max;
      double mmin = ms.front().mass_min, mmax = ms.front().mass_max;
      for (const Measures& m : ms) {
        gmin = std::min(gmin, m.grains_min);
        gmax = std::max(gmax, m.grains_max);
        mmin = std::min(mmin, m.mass_min);
        mmax = std::max(mmax, m.mass_max);
      }
      out << "| " << r.orifice << " | " << (c == 0 ? "anomdiff" : "LAMMPS") << " | "
          << cell(
                 all, [](const Measures& m) { return m.packing; }, "%.4f")
          << " | "
          << cell(
                 all, [](const Measures& m) { return m.fill0; }, "%.2f")
          << " | "
          << cell(
                 all, [](const Measures& m) { return m.fill_min; }, "%.2f")
          << " | "
          << cell(
                 all, [](const Measures& m) { return m.fill_max; }, "%.2f")
          << " | "
          << cell(
                 all, [](const Measures& m) { return m.change; }, "%.4f")
          << " | "
          << cell(
                 all, [](const Measures& m) { return m.airborne_fraction; }, "%.4f")
          << " | " << gmin << "–" << gmax << ", mass " << mmin << "–" << mmax << " |\n";
    }
  }
  out << "\nBoth codes sampled every " << kFrameDt
      << " tau from the opening (LAMMPS dumps; anomdiff's surface.csv rows on that grid); "
         "packing: bulk_packing_fraction with margin 5 d below the fill height at opening.\n\n";
}

void exit_table(std::ostream& out, const std::vector<Row>& rows) {
  out << "### Exit statistics over [T/4, T] (mean ± s.e. across seeds (per seed))\n\n"
      << "| D [d] | code | Fano 0.5 τ | Fano 1 τ | Fano 2 τ | longest gap [τ] | gaps > 10 mean "
         "gaps | Poisson N·e⁻¹⁰ |\n|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    for (int c = 0; c < 2; ++c) {
      const std::vector<Measures>& ms = c == 0 ? r.ours : r.theirs;
      out << "| " << r.orifice << " | " << (c == 0 ? "anomdiff" : "LAMMPS") << " | "
          << cell(
                 ms, [](const Measures& m) { return m.fano[0]; }, "%.3f")
          << " | "
          << cell(
                 ms, [](const Measures& m) { return m.fano[1]; }, "%.3f")
          << " | "
          << cell(
                 ms, [](const Measures& m) { return m.fano[2]; }, "%.3f")
          << " | "
          << cell(
                 ms, [](const Measures& m) { return m.longest_gap; }, "%.3f")
          << " | "
          << cell(
                 ms, [](const Measures& m) { return static_cast<double>(m.long_gaps); }, "%.1f")
          << " | "
          << cell(
                 ms,
                 [](const Measures& m) { return static_cast<double>(m.gaps) * std::exp(-10.0); },
                 "%.4f")
          << " |\n";
    }
  }
  out << "\nLAMMPS records exits at the end of each chunk of " << kChunkSteps
      << " steps (0.01 tau), anomdiff at the step: a LAMMPS gap is known to ±0.01 tau.\n";
}

// Failed runs are results too: listed with their messages.
void failure_list(std::ostream& out, const std::vector<Row>& rows) {
  std::string list;
  for (const Row& r : rows) {
    for (int c = 0; c < 2; ++c) {
      const std::vector<Measures>& all = c == 0 ? r.ours : r.theirs;
      for (std::size_t k = 0; k < all.size(); ++k) {
        if (all[k].failed.empty()) continue;
        char b[96];
        std::snprintf(b, sizeof b, "- D = %g d, seed %zu, %s: ", r.orifice, k + 1,
                      c == 0 ? "anomdiff" : "LAMMPS");
        list += b + all[k].failed + "\n";
      }
    }
  }
  if (!list.empty()) out << "\n### Failed runs\n\n" << list;
}

// Where each seed's LAMMPS pile came from, and how long each code's preparation took.
void preparation_table(std::ostream& out, const Options& o) {
  out << "### Preparation (fill and settle, outlet closed)\n\n| seed | anomdiff: time [tau], "
         "settled | LAMMPS pile | LAMMPS: time [tau], settled |\n|---|---|---|---|\n";
  for (int seed = 1; seed <= o.seeds; ++seed) {
    std::ifstream aj(seed_dir(o, seed) / "anomdiff_pile.json");
    const nlohmann::json a = nlohmann::json::parse(aj);
    std::ifstream info(seed_dir(o, seed) / "lammps_prepare" / "prepare.txt");
    long steps = 0;
    std::string settled;
    const bool own = static_cast<bool>(info >> steps >> settled);
    char b[256];
    std::snprintf(b, sizeof b, "| %d | %.2f, %s | %s | ", seed, a["preparation_time"].get<double>(),
                  a["settled"].get<bool>() ? "yes" : "no (cap)",
                  own ? "its own preparation" : "anomdiff's pile (converted)");
    out << b;
    if (own) {
      std::snprintf(b, sizeof b, "%.2f, %s |\n",
                    static_cast<double>(steps) * dem::IntegratorParams{}.dt, settled.c_str());
      out << b;
    } else {
      out << "— (same state as anomdiff) |\n";
    }
  }
  out << "\n";
}

// Returns flow_table's count of disagreements.
int write_table(const Options& o) {
  std::vector<Row> rows;
  for (double d : o.orifices) {
    Row r{d, {}, {}};
    for (int seed = 1; seed <= o.seeds; ++seed) {
      r.ours.push_back(anomdiff_measures(o, seed, d));
      r.theirs.push_back(lammps_measures(o, seed, d));
    }
    rows.push_back(std::move(r));
  }
  std::ostringstream out;
  out << "## anomdiff vs LAMMPS, the same protocol: " << o.grains << " grains, width " << o.width
      << " d, " << o.time << " tau of discharge, " << o.seeds << " seed(s)\n\n";
  preparation_table(out, o);
  const int disagreements = flow_table(out, rows);
  pile_table(out, rows);
  exit_table(out, rows);
  failure_list(out, rows);
  std::ofstream(o.work / "compare.md") << out.str();
  std::fputs(out.str().c_str(), stdout);
  return disagreements;
}

// ---------------------------------------------------------------- main

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::string> pos;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--only" && k + 1 < argc) {
      o.only = argv[++k];
    } else if (a == "--width" && k + 1 < argc) {
      o.width = std::atof(argv[++k]);
    } else if (a == "--lammps-from-pile") {
      o.lammps_own_seeds = 0;
    } else if (a == "--lammps-own-seeds" && k + 1 < argc) {
      o.lammps_own_seeds = std::atoi(argv[++k]);
    } else {
      pos.push_back(a);
    }
  }
  if (pos.size() < 2) {
    throw std::invalid_argument(
        "usage: dem_silo_compare PEERS_DIR WORKDIR [GRAINS] [TIME] [SEEDS] [ORIFICES] "
        "[--only anomdiff|lammps|lammps-piles|table] [--width W] [--lammps-from-pile] "
        "[--lammps-own-seeds K]");
  }
  o.peers = fs::absolute(pos[0]);
  o.work = fs::absolute(pos[1]);
  if (pos.size() > 2) o.grains = std::atoi(pos[2].c_str());
  if (pos.size() > 3) o.time = std::atof(pos[3].c_str());
  if (pos.size() > 4) o.seeds = std::atoi(pos[4].c_str());
  if (pos.size() > 5) {
    o.orifices.clear();
    std::stringstream ss(pos[5]);
    for (std::string item; std::getline(ss, item, ',');)
      o.orifices.push_back(std::atof(item.c_str()));
  }
  std::sort(o.orifices.begin(), o.orifices.end());  // the floor bands go from the axis out
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    for (int seed = 1; seed <= o.seeds; ++seed) {
      fs::create_directories(seed_dir(o, seed));
      if (o.only.empty() || o.only == "anomdiff") {
        ensure_pile(o, seed, true);  // or wait for the worker that prepares it
        for (double d : o.orifices) run_anomdiff(o, seed, d);
      }
      if (o.only.empty() || o.only == "lammps") {
        if (!lammps_prepares(o, seed)) ensure_pile(o, seed, true);
        ensure_lammps_pile(o, seed);
        for (double d : o.orifices) run_lammps(o, seed, d);
      }
    }
    // Converts anomdiff's piles for the seeds LAMMPS does not prepare (a finished pile only).
    for (int seed = o.lammps_own_seeds + 1; o.only == "lammps-piles" && seed <= o.seeds; ++seed) {
      if (fs::exists(pile_path(o, seed))) ensure_lammps_pile(o, seed);
    }
    // Exit 3: a flow rate disagrees (the long-labelled test dem.lammps_whole_run relies on it).
    if ((o.only.empty() || o.only == "table") && write_table(o) > 0) return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_silo_compare: %s\n", e.what());
    return 1;
  }
  return 0;
}
