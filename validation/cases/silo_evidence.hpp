// Everything the seed paper's silo claims (6-14) and figures (1-6) need from the runs of one
// orifice, computed with the stats library (docs/validation.md gives each choice and why):
//
//   stationary time   per run, from the mean vertical velocity of the tracked grains (the middle
//                     of the silo) in bins of kVelocityBin: the start of the first bin from
//                     which every bin lies within max(3 sd, 10%) of the mean over [T/2, T];
//                     claims 13 and 14 use the exit rate's instead (silo_flow_evidence.hpp);
//   sampling          frames every `stride` samples, stride chosen so that the mean stationary
//                     displacement per frame is about kStepDisplacement = 0.01 d (paper, Sec. 3.1);
//   mean flow         removed per run and regime as a function of x (remove_flow_profile,
//                     strips of kFlowCell): the profile is faster at the axis, and a global
//                     removal would leave the shear as a spurious ballistic term (Var(v) tau^2)
//                     in the MSD; square cells would hold too few grains (silo_tracks.hpp);
//   early regime      from the opening until the mean vertical displacement reaches 2 d (fig. 5);
//   stationary regime from the orifice's stationary time to the end of the runs;
//   pooling           the runs' tracks are pooled; every error is the larger of the pooled fit's
//                     and the run-to-run scatter (silo_estimate.hpp).
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "stats/anderson_darling.hpp"
#include "stats/anomalous_exponent.hpp"
#include "stats/displacement_pdf.hpp"
#include "stats/kolmogorov_smirnov.hpp"
#include "stats/qgaussian_fit.hpp"
#include "validation/cases/silo_estimate.hpp"
#include "validation/cases/silo_run_data.hpp"
#include "validation/cases/silo_tracks.hpp"
#include "validation/cases/silo_velocity_profile.hpp"
#include "validation/cases/window_start_msd.hpp"

namespace anomdiff::validation {

inline constexpr double kStepDisplacement = 0.01;  // [d] mean displacement per frame (paper)
inline constexpr double kFlowCell = 2.0;           // [d] mean-flow strip = the field's cell
inline constexpr double kVelocityBin = 1.0;        // [tau] bins of the stationarity test
inline constexpr double kEarlyDisplacement = 2.0;  // [d] end of the early window (fig. 5)
inline constexpr double kShortDisplacement = 0.1;  // [d] short-window PDF (fig. 2: "< d")
inline constexpr double kLongDisplacement = 2.0;   // [d] long-window PDF (fig. 3: "> d")
inline constexpr double kFreeFallTime = 1.4142135623730951;  // sqrt(2 d/g): fall 1 d from rest

struct AxisCurve {
  std::vector<double> tau, mean_displacement, msd;  // at log-spaced lags
};

// The stationary MSD under one reading of the mean flow (window_start_msd.hpp): displacements
// that start inside the trajectory window, at lags up to the longest whose ends are in the data
// for at least kMinSurvival of the starts (and within the runs' follow time).
struct StationaryMsd {
  FlowRemoval removal = FlowRemoval::kStripVelocity;
  bool ok = false;
  std::string message;
  AxisCurve curve[2];                     // x, y(z)
  stats::LocalSlope slope[2];             // d log MSD / d log tau
  stats::CrossoverFit crossover[2];       // of MSD against the mean displacement
  stats::CrossoverFit time_crossover[2];  // of MSD against tau
  Estimate gamma_short[2], gamma_long[2], crossover_displacement[2], crossover_time[2];
  // The smallest slope of power laws fitted over half-decade windows of lag (a minimum of single
  // local slopes would pick the noise).
  Estimate min_slope[2];
  double max_lag_time = 0.0;  // [tau]
  double survival_at_max_lag[2] = {0.0, 0.0};
  // The survivor bias of window-only tracks at the longest lag: their MSD over the followed
  // grains' MSD, and the share of starts whose pair they keep.
  double window_only_msd_ratio[2] = {0.0, 0.0};
  double window_only_survival[2] = {0.0, 0.0};
};
inline constexpr double kMinSurvival = 0.9;

struct EarlyMsd {
  bool ok = false;
  std::string message;
  bool reached = false;  // the mean displacement reached kEarlyDisplacement within the runs
  double t_end = 0.0, mean_displacement_end = 0.0;
  long lag_end = 0;  // frames (after striding)
  AxisCurve curve[2];
  stats::ExponentFit fit[2];
  // The mean flow removed per lag (remove_mean_displacement_per_lag): the reading claim 9
  // decides on, since the flow accelerates from the opening.
  Estimate gamma[2];
  double msd_ratio_z_over_x = 0.0;  // at t_end
  // The static reading (remove_flow_profile: one velocity per x strip for the whole window),
  // reported beside it.
  stats::ExponentFit fit_static[2];
  Estimate gamma_static[2];
  double msd_ratio_static = 0.0;
};

struct PdfEvidence {
  bool ok = false;
  std::string message;
  double lag_time = 0.0, mean_displacement = 0.0;
  long count = 0;
  stats::QGaussianFit fit;
  Estimate q;
  stats::KsResult ks_three_halves;  // normalised sample against (2/pi)/(1+u^2)^2
  stats::AdResult ad_three_halves;
  stats::Histogram histogram;  // of the displacements normalised by their sd
};

// One point of the Fano-factor curve (claim 14).
struct FanoPoint {
  double bin = 0.0;       // [tau]
  double bin_gaps = 0.0;  // bin / mean gap: the mean count per bin
  long bins = 0;          // whole bins, all runs
  Estimate fano;          // mean over runs; error max(delta method, run scatter)
};

struct FlowEvidence {
  bool from_exit_times = false;  // exits.csv; else flow_rate.csv's bins
  std::vector<double> fano_runs;
  Estimate fano;  // Fano factor of the exit counts (1: Poisson; > 1: bursts and pauses)
  Estimate paused_fraction;
  double rate = 0.0;  // exits per tau, mean over runs
  std::string method;
  // Claim 14 (silo_flow_evidence.hpp): the Fano factor against the bin, and the pauses, over
  // [t_from, T) of each run; from exits.csv only (empty / unknown for flow_rate.csv's bins).
  double t_from = 0.0;                // [tau]
  double mean_gap = 0.0;              // between consecutive exits [tau], mean over runs
  std::vector<FanoPoint> fano_curve;  // at kFanoBins
  long gaps = 0;                      // between consecutive exits, all runs
  long pauses = 0;                    // gaps longer than kPauseGaps of their run's mean gap
  double pauses_poisson = 0.0;        // expected for Poisson streams: sum (n - 1) e^-kPauseGaps
  Estimate pause_ratio;               // pauses / pauses_poisson
  double longest_gap = 0.0;           // in mean gaps, the longest over runs
};

// When the exit rate of an orifice's runs, pooled, becomes stationary (claim 13;
// silo_flow_evidence.hpp gives the definition).
struct ExitRateStationarity {
  bool ok = false;         // every run has exit times (exits.csv)
  std::string message;     // why not ok, or the limitation met
  bool resolved = false;   // the window the counting noise needs fits in T/4
  bool reached = false;    // t_stat <= T/2 (else the "late" rate is not stationary)
  double late_rate = 0.0;  // exits per tau and run over [T/2, T]
  double window = 0.0;     // W [tau] of the running rate
  double late_fano = 1.0;  // max(1, Fano factor of the late counts in bins of W): sets W
  Estimate t_stat;         // [tau]; error: bootstrap over runs
  Estimate discharged;     // grains per run that left before t_stat
  int replicas = 0;        // bootstrap resamples behind the errors
};

struct FieldWindow {
  double t_start = 0.0, t_end = 0.0;
  std::vector<AveragedCell> cells;
};

struct OrificeEvidence {
  double orifice = 0.0;
  int runs = 0;
  std::vector<std::string> notes;  // data limitations met on the way
  double duration = 0.0;           // of the shortest run [tau]
  double frame_dt = 0.0;           // after striding
  long stride = 1;
  double stationary_speed = 0.0;  // |<v_y>| of the tracked grains after t_stat [d/tau]
  std::vector<double> t_stat_runs;
  Estimate t_stat;
  bool t_stat_resolved = false;            // every run became stationary before T/2
  bool t_stat_noisy = false;               // some run's velocity noise hides its transient
  VelocitySeries velocity;                 // pooled, for the figure
  std::vector<FieldWindow> field_windows;  // run-averaged field per window (fig. 1)
  std::vector<AveragedCell> stationary_field;
  VelocityProfileFit profile;           // claim 6: rows, near-outlet Gaussian band, B
  Estimate B;                           // profile.width's B, error also from the per-run fits
  std::vector<double> B_runs;           // over the same rows, NaN where a run has < 3 fitted rows
  StationaryMsd stationary;             // the default reading, kStripVelocity
  std::vector<StationaryMsd> readings;  // every FlowRemoval, the default first
  EarlyMsd early;
  PdfEvidence short_pdf[2], long_pdf[2], early_pdf[2];
  FlowEvidence flow;
  ExitRateStationarity exit_rate;  // claim 13; t_stat above is the velocity's cross-check
};

// The runs of one orifice in seed order (read with read_run). Throws InvalidParameter for an
// empty list.
[[nodiscard]] OrificeEvidence analyse_runs(double orifice, std::span<const RunData> runs);
[[nodiscard]] OrificeEvidence analyse_orifice(double orifice,
                                              std::span<const std::filesystem::path> run_dirs);

// The stationary time of one run (see the header comment); returns T when never stationary.
// `resolvable` (optional) is set false when 3 sd of the late bins exceed 30% of the late mean
// velocity: a transient smaller than the noise cannot be seen, so t_stat carries no information.
[[nodiscard]] double stationary_time(const VelocitySeries& series,
                                     double duration,
                                     bool* resolvable = nullptr);

}  // namespace anomdiff::validation
