#include "dem/silo_outputs.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ios>
#include <stdexcept>
#include <system_error>

#include "dem/free_surface.hpp"

namespace anomdiff::dem {

namespace {

enum Stream {
  kCsv = 0,
  kDump = 1,
  kEnergy = 2,
  kField = 3,
  kExits = 4,
  kSurface = 5,
  kStreams = 6
};
const char* const kNames[kStreams] = {"trajectories.csv",   "trajectories.lammpstrj",
                                      "kinetic_energy.csv", "velocity_field.csv",
                                      "exits.csv",          "surface.csv"};
constexpr double kPackingMargin = 5.0;  // [d] the bulk is this far from walls, floor and surface

// std::ios_base::failure's what() appends the error code's text: the system's reason.
[[noreturn]] void io_fail(const std::filesystem::path& p, const char* what, int error = errno) {
  throw std::ios_base::failure(std::string(what) + " '" + p.string() + "'",
                               std::error_code(error, std::generic_category()));
}

// stdio keeps only a flag, not the errno, of a write that failed before.
[[noreturn]] void earlier_write_failed(const std::filesystem::path& p) {
  throw std::ios_base::failure("cannot write '" + p.string() +
                               "': a write to it failed (a full disk or a file size limit)");
}

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;
constexpr std::size_t kHashChunk = std::size_t{1} << 20;  // [bytes] read at a time

// Extends the FNV-1a checksum h by bytes [from, to) of the file at p (already flushed).
std::uint64_t extend_checksum(const std::filesystem::path& p, long from, long to, std::uint64_t h) {
  if (to <= from) return h;
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) io_fail(p, "cannot read");
  std::vector<unsigned char> buf(std::min<std::size_t>(kHashChunk, to - from));
  long at = from;
  while (at < to) {
    const ssize_t n = ::pread(fd, buf.data(), std::min<std::size_t>(buf.size(), to - at), at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      io_fail(p, "cannot read", error);
    }
    for (ssize_t k = 0; k < n; ++k) {
      h ^= buf[k];
      h *= kFnvPrime;
    }
    at += n;
  }
  ::close(fd);
  return h;
}

}  // namespace

SiloOutputs::SiloOutputs(const std::filesystem::path& dir, const SiloConfig& config)
    : dir_(dir), config_(config) {
  const double dt = config.integrator.dt;
  sample_steps_ = std::max(1L, std::lround(config.output.sample_dt / dt));
  energy_steps_ = std::max(1L, std::lround(config.output.energy_dt / dt));
  window_steps_ = std::max(1L, std::lround(config.output.field_window / dt));
  for (int k = 0; k < kStreams; ++k) names_.emplace_back(kNames[k]);
}

SiloOutputs::~SiloOutputs() {
  for (std::FILE* f : files_) {
    if (f) std::fclose(f);
  }
}

std::filesystem::path SiloOutputs::part_path(int stream) const {
  return dir_ / (names_[stream] + ".part");
}

void SiloOutputs::open_all(const char* mode) {
  files_.assign(kStreams, nullptr);
  for (int k = 0; k < kStreams; ++k) {
    if (k == kDump && !config_.output.lammps_dump) continue;
    const std::filesystem::path p = part_path(k);
    files_[k] = std::fopen(p.c_str(), mode);
    if (!files_[k]) io_fail(p, "cannot open");
    std::fseek(files_[k], 0, SEEK_END);  // append mode's initial position is unspecified
  }
}

void SiloOutputs::start() {
  hash_.assign(kStreams, kFnvOffset);
  hashed_.assign(kStreams, 0);
  open_all("wb");
  std::fputs("id,t,x,y\n", files_[kCsv]);
  std::fputs("t,phase,ke_per_grain\n", files_[kEnergy]);
  std::fputs("window,t_start,t_end,x,y,vy,samples\n", files_[kField]);
  std::fputs("t,id\n", files_[kExits]);
  std::fputs("t,fill_height,airborne,in_flight,max_speed,packing,pile\n", files_[kSurface]);
}

void SiloOutputs::append_energy_rows(const std::string& rows) {
  std::fputs(rows.c_str(), files_[kEnergy]);
}

std::string SiloOutputs::energy_row(const SiloSimulation& sim, long energy_steps) {
  if (sim.steps() % energy_steps != 0 && !sim.just_opened()) return {};
  const Particles& p = sim.system().particles;
  char row[96];
  std::snprintf(row, sizeof row, "%.10g,%d,%.10g\n", sim.time(), static_cast<int>(sim.phase()),
                p.size() ? sim.system().kinetic_energy() / static_cast<double>(p.size()) : 0.0);
  return row;
}

std::string SiloOutputs::verify_streams(const State& s) const {
  if (s.file_sizes.size() != kStreams || s.file_hashes.size() != kStreams) {
    return "the checkpoint records " + std::to_string(s.file_sizes.size()) + " streams, not " +
           std::to_string(kStreams);
  }
  for (int k = 0; k < kStreams; ++k) {
    if (k == kDump && !config_.output.lammps_dump) continue;
    const std::filesystem::path p = part_path(k);
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) io_fail(p, "cannot read");
    const long want = s.file_sizes[k];
    if (want < 0 || st.st_size < want) {
      return p.string() + " holds " + std::to_string(st.st_size) + " bytes, the checkpoint wrote " +
             std::to_string(want) +
             ": the stream was cut short after the checkpoint and cannot be continued";
    }
    if (extend_checksum(p, 0, want, kFnvOffset) != s.file_hashes[k]) {
      return p.string() + ": its first " + std::to_string(want) +
             " bytes differ from what the checkpoint wrote (checksum): the stream was changed "
             "and cannot be continued";
    }
  }
  return {};
}

void SiloOutputs::resume(const State& s) {
  if (const std::string why = verify_streams(s); !why.empty()) {
    throw std::invalid_argument("RunSiloOptions.resume " + dir_.string() + ": " + why);
  }
  state_ = s;
  hash_.assign(kStreams, kFnvOffset);
  hashed_.assign(kStreams, 0);
  for (int k = 0; k < kStreams; ++k) {
    if (k == kDump && !config_.output.lammps_dump) continue;
    const std::filesystem::path p = part_path(k);
    if (::truncate(p.c_str(), s.file_sizes[k]) != 0) io_fail(p, "cannot truncate");
    hash_[k] = s.file_hashes[k];
    hashed_[k] = s.file_sizes[k];
  }
  open_all("ab");
}

void SiloOutputs::setup_window(const SiloSimulation& sim) {
  const Particles& p = sim.system().particles;
  double centre = config_.output.window_centre_y;
  if (centre < 0.0) {  // the middle of the pile: twice the mean height is its top
    double sum = 0.0;
    for (double y : p.y) sum += y;
    centre = p.size() ? sum / static_cast<double>(p.size()) : 0.0;
  }
  state_.window_x0 = -0.5 * config_.output.window_width;
  state_.window_y0 = centre - 0.5 * config_.output.window_height;
  const double cell = config_.output.field_cell;
  state_.field_nx = std::max(1, static_cast<int>(std::ceil(config_.silo.width / cell)));
  state_.field_y_top = 1.2 * sim.geometry().fill_height + 2.0;
  state_.field_ny = std::max(1, static_cast<int>(std::ceil(state_.field_y_top / cell)));
  const std::size_t cells = static_cast<std::size_t>(state_.field_nx) * state_.field_ny;
  state_.field_sum_vy.assign(cells, 0.0);
  state_.field_count.assign(cells, 0);
}

bool SiloOutputs::reads_grains_after(const SiloSimulation& sim, long steps) const noexcept {
  if (steps % energy_steps_ == 0) return true;
  // A step that opens the outlet (just_opened) is a settling check, never run mid-step.
  if (sim.phase() != Phase::kDischarge) return false;
  const long k = sim.discharge_steps() + (steps - sim.steps());
  return k % energy_steps_ == 0 || k % sample_steps_ == 0;
}

void SiloOutputs::observe(const SiloSimulation& sim) {
  if (sim.mid_step() && reads_grains_after(sim, sim.steps())) {
    throw std::logic_error("SiloOutputs::observe: the grains are mid-step at a sample");
  }
  const std::string row = energy_row(sim, energy_steps_);
  if (!row.empty()) std::fputs(row.c_str(), files_[kEnergy]);
  if (sim.phase() != Phase::kDischarge) return;
  if (sim.just_opened()) setup_window(sim);
  write_exits(sim);
  const long k = sim.discharge_steps();
  if (k % energy_steps_ == 0) sample_surface(sim);
  if (k % sample_steps_ == 0) {
    sample_trajectories(sim);
    measure_displacements(sim);
    accumulate_field(sim);
  }
  if (k > 0 && k % window_steps_ == 0) {
    const long w = k / window_steps_ - 1;
    const double dt = config_.integrator.dt;
    write_field_window(w, w * window_steps_ * dt, (w + 1) * window_steps_ * dt);
  }
}

void SiloOutputs::sample_trajectories(const SiloSimulation& sim) {
  const Particles& p = sim.system().particles;
  const double x0 = state_.window_x0, y0 = state_.window_y0;
  const double x1 = x0 + config_.output.window_width, y1 = y0 + config_.output.window_height;
  const double t = sim.discharge_time();
  const double follow = config_.output.follow_time;
  std::vector<std::int64_t>& fid = state_.follow_id;
  std::vector<double>& seen = state_.follow_seen;
  if (fid.size() < p.size()) {
    fid.resize(p.size(), -1);
    seen.resize(p.size(), 0.0);
  }
  in_window_.clear();
  written_.clear();
  double ylo = y0, yhi = y1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i] >= x0 && p.x[i] < x1 && p.y[i] >= y0 && p.y[i] < y1) {
      in_window_.push_back(static_cast<int>(i));
      written_.push_back(static_cast<int>(i));
      fid[i] = p.id[i];
      seen[i] = t;
    } else if (follow > 0.0 && fid[i] == p.id[i] && t - seen[i] <= follow + 1e-9) {
      written_.push_back(static_cast<int>(i));
      ylo = std::min(ylo, p.y[i]);
      yhi = std::max(yhi, p.y[i]);
    }
  }
  // As "%lld,%.10g,%.10g,%.10g\n" (core/text_rows.hpp).
  for (int i : written_) {
    rows_.integer(p.id[i]).text(',').number(t, 10).text(',').number(p.x[i], 10).text(',');
    rows_.number(p.y[i], 10).text('\n');
  }
  rows_.write_to(files_[kCsv]);
  if (std::FILE* f = files_[kDump]) {
    // With grains followed beyond the window the box is the silo's width and the written rows'
    // height range.
    const double bx0 = follow > 0.0 ? -0.5 * config_.silo.width : x0;
    const double bx1 = follow > 0.0 ? 0.5 * config_.silo.width : x1;
    std::fprintf(f,
                 "ITEM: TIME\n%.10g\nITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ATOMS\n%zu\n"
                 "ITEM: BOX BOUNDS ff ff pp\n%.10g %.10g\n%.10g %.10g\n-0.5 0.5\n"
                 "ITEM: ATOMS id x y vx vy radius\n",
                 t, sim.discharge_steps(), written_.size(), bx0, bx1, ylo, yhi);
    // As "%lld %.10g %.10g %.10g %.10g %.6g\n".
    for (int i : written_) {
      rows_.integer(p.id[i]).text(' ').number(p.x[i], 10).text(' ').number(p.y[i], 10);
      rows_.text(' ').number(p.vx[i], 10).text(' ').number(p.vy[i], 10).text(' ');
      rows_.number(p.radius[i], 6).text('\n');
    }
    rows_.write_to(f);
  }
}

void SiloOutputs::write_exits(const SiloSimulation& sim) {
  const auto& t = sim.exit_times();
  const auto& id = sim.exit_ids();
  for (auto k = static_cast<std::size_t>(state_.exits_written); k < t.size(); ++k) {
    std::fprintf(files_[kExits], "%.10g,%lld\n", t[k], static_cast<long long>(id[k]));
  }
  state_.exits_written = static_cast<long>(t.size());
}

void SiloOutputs::sample_surface(const SiloSimulation& sim) {
  const System& sys = sim.system();
  const Particles& p = sys.particles;
  // A reinserted grain in flight touches only the support it was put on: it is airborne.
  const std::vector<int> pile = pile_grains(p, sys.walls, sys.list, sim.in_flight());
  const FreeSurface fs = free_surface(p, pile, config_.silo.width, kSurfaceColumn);
  double speed = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.y[i] > 0.0) speed = std::max(speed, std::hypot(p.vx[i], p.vy[i]));
  }
  const auto in_flight = static_cast<long>(sim.grains_in_flight());
  const double packing =
      bulk_packing_fraction(p, config_.silo.width, fs.fill_height, kPackingMargin);
  const long in_pile = std::count(pile.begin(), pile.end(), 1);
  std::fprintf(files_[kSurface], "%.10g,%.10g,%ld,%ld,%.10g,%.10g,%ld\n", sim.discharge_time(),
               fs.fill_height, fs.airborne, in_flight, speed, packing, in_pile);
  SurfaceExtremes& e = state_.surface;
  if (e.samples == 0) {  // the opening
    e.fill_min = e.fill_max = e.fill_at_opening = fs.fill_height;
    e.packing_at_opening = e.packing_min = packing;
  } else {
    e.fill_min = std::min(e.fill_min, fs.fill_height);
    e.fill_max = std::max(e.fill_max, fs.fill_height);
  }
  if (e.samples == 0 || fs.airborne > e.airborne_max) {
    e.airborne_max = fs.airborne;
    e.airborne_max_t = sim.discharge_time();
  }
  e.in_flight_max = std::max(e.in_flight_max, in_flight);
  e.packing_min = std::min(e.packing_min, packing);
  // Grain area is conserved: h(t) phi(t) = h(0) phi(0) up to the wall and surface layers.
  if (packing > 0.0 && e.packing_at_opening > 0.0 && e.fill_at_opening > 0.0) {
    const double balance = (fs.fill_height * packing) / (e.fill_at_opening * e.packing_at_opening);
    e.mass_balance_max_deviation = std::max(e.mass_balance_max_deviation, std::abs(balance - 1.0));
  }
  e.speed_max = std::max(e.speed_max, speed);
  ++e.samples;
}

// Uses in_window_ of the sample just written. A grain counts when the same track was in the
// window at the previous sample too (a reinserted grain has a new id).
void SiloOutputs::measure_displacements(const SiloSimulation& sim) {
  const Particles& p = sim.system().particles;
  const bool stationary =
      sim.discharge_time() >= kStationaryFraction * config_.protocol.discharge_time - 1e-12;
  std::vector<double>& px = state_.prev_x;
  std::vector<double>& py = state_.prev_y;
  std::vector<std::int64_t>& pid = state_.prev_id;
  if (pid.size() < p.size()) {
    px.resize(p.size(), 0.0);
    py.resize(p.size(), 0.0);
    pid.resize(p.size(), -1);
  }
  for (int i : in_window_) {
    if (pid[i] != p.id[i]) continue;
    const double d = std::hypot(p.x[i] - px[i], p.y[i] - py[i]);
    state_.disp_sum_all += d;
    ++state_.disp_pairs_all;
    if (stationary) {
      state_.disp_sum_stationary += d;
      ++state_.disp_pairs_stationary;
    }
  }
  std::fill(pid.begin(), pid.end(), -1);
  for (int i : in_window_) {
    px[i] = p.x[i];
    py[i] = p.y[i];
    pid[i] = p.id[i];
  }
}

void SiloOutputs::accumulate_field(const SiloSimulation& sim) {
  const Particles& p = sim.system().particles;
  const double cell = config_.output.field_cell, half_w = 0.5 * config_.silo.width;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double cx = std::floor((p.x[i] + half_w) / cell), cy = std::floor(p.y[i] / cell);
    if (cx < 0 || cy < 0 || cx >= state_.field_nx || cy >= state_.field_ny) continue;
    const std::size_t c =
        static_cast<std::size_t>(cy) * state_.field_nx + static_cast<std::size_t>(cx);
    state_.field_sum_vy[c] += p.vy[i];
    ++state_.field_count[c];
  }
}

void SiloOutputs::write_field_window(long window, double t0, double t1) {
  const double cell = config_.output.field_cell, half_w = 0.5 * config_.silo.width;
  for (int cy = 0; cy < state_.field_ny; ++cy) {
    for (int cx = 0; cx < state_.field_nx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * state_.field_nx + cx;
      const long n = state_.field_count[c];
      std::fprintf(files_[kField], "%ld,%.10g,%.10g,%.10g,%.10g,%.10g,%ld\n", window, t0, t1,
                   -half_w + (cx + 0.5) * cell, (cy + 0.5) * cell,
                   n ? state_.field_sum_vy[c] / static_cast<double>(n) : 0.0, n);
    }
  }
  std::fill(state_.field_sum_vy.begin(), state_.field_sum_vy.end(), 0.0);
  std::fill(state_.field_count.begin(), state_.field_count.end(), 0);
}

SiloOutputs::State SiloOutputs::checkpoint_state() {
  state_.file_sizes.assign(kStreams, 0);
  state_.file_hashes.assign(kStreams, kFnvOffset);
  for (int k = 0; k < kStreams; ++k) {
    if (!files_[k]) continue;
    // A failed write (a full disk) sets the error flag and may drop its bytes: a checkpoint
    // of that stream would record a hole.
    if (std::ferror(files_[k])) earlier_write_failed(part_path(k));
    if (std::fflush(files_[k]) != 0) io_fail(part_path(k), "cannot write");
    const long size = std::ftell(files_[k]);
    if (size < 0) io_fail(part_path(k), "cannot write");
    hash_[k] = extend_checksum(part_path(k), hashed_[k], size, hash_[k]);
    hashed_[k] = size;
    if (::fsync(::fileno(files_[k])) != 0) io_fail(part_path(k), "cannot flush");
    state_.file_sizes[k] = size;
    state_.file_hashes[k] = hash_[k];
  }
  return state_;
}

void SiloOutputs::finish() {
  for (int k = 0; k < kStreams; ++k) {
    if (!files_[k]) continue;
    const bool failed = std::ferror(files_[k]) != 0;  // fclose would not report an old failure
    if (std::fclose(files_[k]) != 0 || failed) {
      files_[k] = nullptr;
      if (failed) earlier_write_failed(part_path(k));
      io_fail(part_path(k), "cannot write");
    }
    files_[k] = nullptr;
    const std::filesystem::path part = part_path(k);
    std::filesystem::rename(part, dir_ / names_[k]);
  }
}

}  // namespace anomdiff::dem
