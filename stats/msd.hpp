// Mean squared displacements per component, of two kinds (always named in outputs):
//
//   aging:          MSD_a(tau) = < (x(t_ref + tau) - x(t_ref))^2 >_tracks
//                   the ensemble mean over the tracks present at both t_ref and t_ref + tau;
//                   the NLDE's <x^2> ~ t^gamma (seed paper, Eq. 12) refers to this kind, with
//                   t_ref the opening of the outlet.
//   time-averaged:  MSD_ta(tau = m dt) = sum_i S_i(m) / sum_i (N_i - m),
//                   S_i(m) = sum_{k=0}^{N_i-m-1} (x_{k+m} - x_k)^2,
//                   pooled over tracks i of N_i frames (for equal lengths this is the mean of
//                   the per-track time averages, MDAnalysis EinsteinMSD's definition).
//
// S_i(m) by the FFT algorithm (Kneller et al., Comput. Phys. Commun. 2000; Calandrini et al.,
// Collection SFN 12, 2011): with a = x - mean(x) (the MSD is shift invariant; centring keeps
// the cancellation below small),
//   S_i(m) = S1(m) - 2 A(m),  S1(m) = sum_{k<N-m} (a_{k+m}^2 + a_k^2),
//   A(m) = sum_{k<N-m} a_k a_{k+m} = IFFT(|FFT(a zero-padded to >= 2N)|^2)(m).
// Because sum_i A_i = IFFT(sum_i |FFT(a_i)|^2) for tracks padded to the same length, the
// ensemble needs one forward FFT per track and one inverse FFT per padded length. Rounding:
// the absolute error of every S(m) is below 3 log2(2N) eta sum a^2, eta ~ 7 eps (a length-M
// FFT has relative 2-norm error <= log2(M) eta: Higham, Accuracy and Stability of Numerical
// Algorithms, 2nd ed., Thm 24.2; forward, |.|^2, inverse). Relative to S(m) that is ~1e-12 at
// short lags but can be large at the longest ones, where S(m) has few terms and may be tiny
// (squared_displacement_sums_error_bound; tested against the direct O(N^2) sum).
#pragma once

#include <Eigen/Dense>
#include <span>
#include <string>
#include <vector>

#include "stats/trajectory.hpp"

namespace anomdiff::stats {

enum class MsdKind { kAging, kTimeAveraged };
[[nodiscard]] const char* msd_kind_name(MsdKind kind) noexcept;  // "aging", "time-averaged"

struct MsdOptions {
  MsdKind kind = MsdKind::kTimeAveraged;
  long reference_frame = 0;  // t_ref as a frame index (aging only)
  long max_lag = 0;          // largest lag in frames; 0: all lags the data have
  int threads = 0;           // 0: std::thread::hardware_concurrency()
};

// Throws InvalidParameter for a negative reference_frame or max_lag; every function taking
// MsdOptions calls it first.
void validate(const MsdOptions& options);

struct MsdCurve {
  MsdKind kind = MsdKind::kTimeAveraged;
  Axis axis = Axis::kX;
  long reference_frame = 0;  // aging only
  std::vector<long> lags;    // 1, 2, ..., in frames
  std::vector<double> tau;   // lags * frame_dt
  std::vector<double> msd;
  std::vector<double> pairs;              // displacements averaged at each lag (tracks for aging)
  std::vector<double> mean_displacement;  // <x(t + tau) - x(t)> over the same pairs, signed
};

// The frame k of a reference time on the tracks' grid: t_ref = t0 + k frame_dt within 1e-6 of a
// frame (the readers' grid tolerance), 0 <= k < n_frames. Throws InvalidParameter(where, name)
// naming the range otherwise.
[[nodiscard]] long reference_frame_of(const TrackSet& tracks,
                                      double t_ref,
                                      const std::string& where,
                                      const std::string& name);

// Throws InvalidParameter when no lag can be formed (e.g. t_ref after every track's end).
[[nodiscard]] MsdCurve compute_msd(const TrackSet& tracks, Axis axis, const MsdOptions& options);
// compute_msd(...) without the squares: its lags, tau, pairs and mean_displacement (the same
// values, digit for digit), msd left empty. O(samples), no FFT: for the mean flow.
[[nodiscard]] MsdCurve mean_displacement(const TrackSet& tracks,
                                         Axis axis,
                                         const MsdOptions& options);

// S(m) = sum_{k<N-m} (x_{k+m} - x_k)^2 for m = 0..max_lag (<= N-1), by FFT (FFTW, estimate
// plans: deterministic) and by the direct double sum; exposed for tests and benchmarks.
[[nodiscard]] std::vector<double> squared_displacement_sums_fft(std::span<const double> x,
                                                                long max_lag);
[[nodiscard]] std::vector<double> squared_displacement_sums_direct(std::span<const double> x,
                                                                   long max_lag);
// The a priori bound above on |S_fft(m) - S(m)|, the same for every lag.
[[nodiscard]] double squared_displacement_sums_error_bound(std::span<const double> x);

// Per-track MSDs at the given lags for the tracks that cover every one of them (aging: the
// track spans t_ref .. t_ref + max(lags); time-averaged: N_i > max(lags)), one row per track:
// the input of the exponent's covariance (stats/anomalous_exponent.hpp).
[[nodiscard]] Eigen::MatrixXd per_track_msd(const TrackSet& tracks,
                                            Axis axis,
                                            const MsdOptions& options,
                                            std::span<const long> lags);

}  // namespace anomdiff::stats
