// Streaming outputs of a silo run (formats in docs/dem_output_format.md). Every file is written
// as "<name>.part" while the run goes on and renamed to <name> when the run completes. A
// checkpoint records each file's length and the FNV-1a checksum of those bytes; a resumed run
// first verifies both (verify_streams: a stream cut shorter or changed is refused, never padded
// or continued), then truncates the files back to those lengths and appends, which makes the
// finished files byte-identical to an uninterrupted run's.
//
//   trajectories.csv       id,t,x,y of the grains inside the window, every sample_dt, and of
//                          the grains followed for follow_time after they left it
//   trajectories.lammpstrj the same samples as a LAMMPS text dump
//   kinetic_energy.csv     t,phase,ke_per_grain every energy_dt, both phases
//   velocity_field.csv     coarse-grained v_y on a grid, one block per time window
//   exits.csv              t,id of every grain that left through the outlet, in exit order
//   surface.csv            t,fill_height,airborne,in_flight,max_speed,packing,pile every
//                          energy_dt of the discharge: the whole-run checks
//                          (dem/free_surface.hpp)
// It also measures the mean displacement of the window's grains between consecutive samples
// (docs/dem_output_format.md "summary.json").
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/text_rows.hpp"
#include "dem/simulation.hpp"

namespace anomdiff::dem {

// The stationary part of a discharge of length T is [kStationaryFraction T, T]: the first
// quarter is the start-up transient (flow rate, sample displacement, intermittency).
inline constexpr double kStationaryFraction = 0.25;

// Extremes of surface.csv over the discharge (summary.json "pile").
struct SurfaceExtremes {
  long samples = 0;
  double fill_min = 0, fill_max = 0;  // mean free-surface height [d]
  long airborne_max = 0;              // grains above the free surface with no contact
  double airborne_max_t = 0;          // when [tau since opening]
  long in_flight_max = 0;             // reinserted grains not landed yet
  double speed_max = 0;               // largest speed of a grain inside the silo (y > 0) [d/tau]
  double packing_at_opening = 0;      // bulk packing fraction (dem/free_surface.hpp)
  double packing_min = 0;
  double fill_at_opening = 0;  // the first sample, at the opening [d]
  // max |h(t) phi(t) / (h(0) phi(0)) - 1|: the pile's grain area, conserved by the reinsertion
  double mass_balance_max_deviation = 0;
};

class SiloOutputs {
 public:
  // Field accumulators and the window, all of which a checkpoint carries.
  struct State {
    double window_x0 = 0, window_y0 = 0;  // lower-left corner of the trajectory window
    int field_nx = 0, field_ny = 0;
    double field_y_top = 0;
    std::vector<double> field_sum_vy;
    std::vector<long> field_count;
    std::vector<long> file_sizes;  // one per stream, in open order
    // FNV-1a 64 of each stream's first file_sizes[k] bytes.
    std::vector<std::uint64_t> file_hashes;
    long exits_written = 0;  // rows in exits.csv
    // Previous sample, per particle slot (id -1: not in the window then), and the sums of
    // |r(t + sample_dt) - r(t)| over grains in the window at both samples: all samples, and
    // the stationary part.
    std::vector<double> prev_x, prev_y;
    std::vector<std::int64_t> prev_id;
    // Per particle slot: the id last seen inside the window (-1: none) and when [tau since
    // opening]; a reinserted grain has a new id, so a slot's old track is not continued.
    std::vector<std::int64_t> follow_id;
    std::vector<double> follow_seen;
    double disp_sum_all = 0, disp_sum_stationary = 0;
    long disp_pairs_all = 0, disp_pairs_stationary = 0;
    SurfaceExtremes surface;
  };

  SiloOutputs(const std::filesystem::path& dir, const SiloConfig& config);
  ~SiloOutputs();
  SiloOutputs(const SiloOutputs&) = delete;
  SiloOutputs& operator=(const SiloOutputs&) = delete;

  // Fresh run: creates (truncates) the .part files and writes the headers.
  void start();
  // "" when every .part file holds at least s.file_sizes bytes whose checksum is
  // s.file_hashes; otherwise why not, naming the file. Throws std::ios_base::failure when a
  // .part file cannot be read (deleted: exit 4).
  [[nodiscard]] std::string verify_streams(const State& s) const;
  // Resume: verifies the streams (throws std::invalid_argument with verify_streams' reason),
  // truncates the .part files to s.file_sizes and reopens them for appending.
  void resume(const State& s);
  // Called after every step.
  void observe(const SiloSimulation& sim);
  // Whether observe() after the step that takes sim to `steps` steps reads the grains (an
  // energy row, a surface or trajectory sample); when not, that step may be run with
  // SiloSimulation::step(false).
  [[nodiscard]] bool reads_grains_after(const SiloSimulation& sim, long steps) const noexcept;
  // Appends text to kinetic_energy.csv (the preparation's rows of a prepared pile).
  void append_energy_rows(const std::string& rows);
  // The kinetic_energy.csv row that observe() writes now, or "" (shared with dem/pile.cpp).
  [[nodiscard]] static std::string energy_row(const SiloSimulation& sim, long energy_steps);
  // Flushes the streams; the returned state has their current lengths and checksums. Throws
  // std::ios_base::failure if any write to a stream failed since it was opened (a full disk).
  [[nodiscard]] State checkpoint_state();
  // Flushes, closes and renames every .part file to its final name.
  void finish();

  [[nodiscard]] const State& state() const noexcept { return state_; }

 private:
  void open_all(const char* mode);
  [[nodiscard]] std::filesystem::path part_path(int stream) const;
  void sample_trajectories(const SiloSimulation& sim);
  void measure_displacements(const SiloSimulation& sim);
  void write_exits(const SiloSimulation& sim);
  void sample_surface(const SiloSimulation& sim);
  void accumulate_field(const SiloSimulation& sim);
  void write_field_window(long window, double t0, double t1);
  void setup_window(const SiloSimulation& sim);

  std::filesystem::path dir_;
  SiloConfig config_;
  State state_;
  std::vector<std::string> names_;
  std::vector<std::FILE*> files_;
  // Running checksum of each stream and how many of its bytes it covers: a checkpoint reads
  // only what was written since the last one.
  std::vector<std::uint64_t> hash_;
  std::vector<long> hashed_;
  long sample_steps_ = 1, energy_steps_ = 1, window_steps_ = 1;
  std::vector<int> in_window_;  // reused buffers: no allocation per sample after warm-up
  std::vector<int> written_;    // in_window_ and the grains followed beyond it
  core::TextRows rows_;         // the sample's trajectory rows, one fwrite per file
  std::string line_;
};

}  // namespace anomdiff::dem
