// Intermittency of the outflow from the exit times (exits.csv): rate, gaps between exits,
// the Fano factor of the counts in time bins with its standard error, and pauses.
// Definitions (docs/dem.md "Intermittency"):
//   - exits: the exit times t with t0 <= t < t1, n of them; rate = n / (t1 - t0);
//   - gaps: the n - 1 differences of consecutive exits; mean_gap is their mean (0 if n < 2);
//     longest_gap also counts the boundary gaps t0 -> first exit and last exit -> t1 (t1 - t0
//     when n = 0);
//   - Fano factor F = s^2 / m of the counts c_1..c_M in the M = floor((t1 - t0)/bin) whole bins
//     of width bin from t0 (a trailing partial bin is dropped), s^2 with the M - 1 denominator.
//     F = 1 for a Poisson process, F -> 0 for a regular one, F > 1 for bursts and pauses
//     (Cox & Lewis, The Statistical Analysis of Series of Events, 1966, ch. 5). NaN if m = 0
//     or M < 2;
//   - fano_factor_err: delta method for F = g(m, s^2) with the sample central moments of the
//     counts, assuming independent bins (bins longer than the correlation time):
//       Var F ~ [mu4 - s^4 (M-3)/(M-1)] / (M m^2) + s^4 s^2 / (M m^4) - 2 s^2 mu3 / (M m^3);
//     for a Poisson process this is 2/M (the classical variance of the index of dispersion);
//   - pauses: gaps (boundary gaps included) longer than `pause` [tau], a threshold the caller
//     states, typically a multiple of mean_gap; paused_fraction = sum of those gaps / (t1 - t0).
#pragma once

#include <filesystem>
#include <span>
#include <vector>

namespace anomdiff::dem {

struct Intermittency {
  long exits = 0;                // exits in [t0, t1)
  double rate = 0.0;             // exits / (t1 - t0)
  double mean_gap = 0.0;         // mean time between consecutive exits
  double longest_gap = 0.0;      // longest time between consecutive exits (or t0->first, last->t1)
  double fano_factor = 0.0;      // var/mean of counts in bins of `bin`; 1 for a Poisson process
  double fano_factor_err = 0.0;  // its standard error (delta method, independent bins)
  long pauses = 0;               // gaps longer than `pause`
  double paused_fraction = 0.0;  // fraction of [t0, t1) spent in such pauses
  long bins = 0;                 // M: whole bins used for the Fano factor
  double bin = 0.0;              // their width [tau]
  double pause = 0.0;            // the pause threshold used [tau]
};

// The time bins of flow_rate.csv (dem/run_silo.cpp writes it; a LAMMPS run's exits.txt is binned
// alike, validation/cases/lammps_run_data.hpp): count() bins of width `bin` from 0 cover
// [0, t_end], the last one possibly shorter; an exit at time t is counted in bin_of(t), one at
// a bin's end in that bin.
struct FlowBins {
  double t_end = 0.0, bin = 1.0;  // [tau]

  [[nodiscard]] long count() const noexcept;
  [[nodiscard]] long bin_of(double t) const noexcept;
  [[nodiscard]] double start(long b) const noexcept { return static_cast<double>(b) * bin; }
  [[nodiscard]] double end(long b) const noexcept;
};

// Reads exits.csv (header "t,id", rows "t,id", t non-decreasing). Throws std::invalid_argument
// "FILE:LINE: ..." on a malformed file.
[[nodiscard]] std::vector<double> read_exit_times(const std::filesystem::path& exits_csv);

// exit_times non-decreasing. Throws std::invalid_argument unless t1 > t0, bin > 0, pause > 0
// (all finite).
[[nodiscard]] Intermittency flow_intermittency(
    std::span<const double> exit_times, double t0, double t1, double bin, double pause);

}  // namespace anomdiff::dem
