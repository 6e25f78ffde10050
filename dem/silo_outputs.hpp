// Streaming outputs of a silo run (formats in docs/dem_output_format.md). Every file is written
// as "<name>.part" while the run goes on and renamed to <name> when the run completes. A
// checkpoint records each file's length; a resumed run truncates the files back to those
// lengths and appends, which makes the finished files byte-identical to an uninterrupted run's.
//
//   trajectories.csv       id,t,x,y of the grains inside the window, every sample_dt
//   trajectories.lammpstrj the same samples as a LAMMPS text dump
//   kinetic_energy.csv     t,phase,ke_per_grain every energy_dt, both phases
//   velocity_field.csv     coarse-grained v_y on a grid, one block per time window
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "dem/simulation.hpp"

namespace anomdiff::dem {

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
  };

  SiloOutputs(const std::filesystem::path& dir, const SiloConfig& config);
  ~SiloOutputs();
  SiloOutputs(const SiloOutputs&) = delete;
  SiloOutputs& operator=(const SiloOutputs&) = delete;

  // Fresh run: creates (truncates) the .part files and writes the headers.
  void start();
  // Resume: truncates the .part files to s.file_sizes and reopens them for appending.
  void resume(const State& s);
  // Called after every step.
  void observe(const SiloSimulation& sim);
  // Flushes the streams; the returned state has their current lengths.
  [[nodiscard]] State checkpoint_state();
  // Flushes, closes and renames every .part file to its final name.
  void finish();

  [[nodiscard]] const State& state() const noexcept { return state_; }

 private:
  void open_all(const char* mode);
  void sample_trajectories(const SiloSimulation& sim);
  void accumulate_field(const SiloSimulation& sim);
  void write_field_window(long window, double t0, double t1);
  void setup_window(const SiloSimulation& sim);

  std::filesystem::path dir_;
  SiloConfig config_;
  State state_;
  std::vector<std::string> names_;
  std::vector<std::FILE*> files_;
  long sample_steps_ = 1, energy_steps_ = 1, window_steps_ = 1;
  std::vector<int> in_window_;  // reused buffer: no allocation per sample after warm-up
  std::string line_;
};

}  // namespace anomdiff::dem
