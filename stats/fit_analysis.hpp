// The whole `anomdiff fit` analysis as one library call: read -> window -> drift removal ->
// MSD (named kind) -> gamma with its interval, local slope and crossover -> displacement PDF
// at a lag -> q by maximum likelihood (+ goodness of fit, LR test, histogram LSQ) -> the link
// gamma = 2/(3 - q). The CLI (cli/fit_command.cpp) only parses options and prints this.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <istream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stats/anomalous_exponent.hpp"
#include "stats/displacement_pdf.hpp"
#include "stats/drift.hpp"
#include "stats/msd.hpp"
#include "stats/q_gamma_link.hpp"
#include "stats/qgaussian_fit.hpp"
#include "stats/track_bootstrap.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats {

struct FitOptions {
  ReadOptions read;
  bool remove_drift = true;      // subtract the global mean velocity per component
  double local_flow_cell = 0.0;  // > 0: subtract the coarse-grained local mean flow instead
  MsdKind kind = MsdKind::kAging;
  std::optional<double> t_ref;  // aging reference time; default: the first frame
  std::vector<long> lags;       // fit lags in frames; empty: automatic_lags
  long displacement_lag = 0;    // frames; 0: the geometric middle of the fitted lags
  // Track resamples (stats/track_bootstrap.hpp) for q's error and the gamma-q correlation;
  // gamma's interval takes gamma_resamples. 0: no bootstrap, the sandwich and the observed
  // information (independent, light-tailed data only; the time-averaged kind then gives no
  // verdict).
  int bootstrap = 200;
  int gamma_resamples = 1000;
  std::uint64_t seed = 1;
  double level = 0.95;  // of the gamma interval and of the link's verdict
  int threads = 0;
  // A file at least this large is read once per axis, keeping one coordinate at a time
  // (ReadOptions::one_axis): half the memory (8 bytes a sample instead of 16) for reading it
  // twice, with results identical to one read of both. Only for a regular file, without
  // local_flow_cell and read.max_jump (they need both coordinates at once). 0: always.
  std::uintmax_t one_axis_from_bytes = std::uintmax_t{1} << 30;
  // Told each stage as it starts ("axis x: MSD and gamma", ...): the command's progress lines.
  std::function<void(const std::string&)> progress;
};

// Throws InvalidParameter naming the field (level outside (0, 1), a negative bootstrap count,
// ...); analyse_tracks calls it first.
void validate(const FitOptions& options);

// "A:B" (12 log-spaced lags from A to B) or "1,2,4,8" (frames). Throws std::invalid_argument.
[[nodiscard]] std::vector<long> parse_lags(std::string_view text);

struct AxisAnalysis {
  Axis axis = Axis::kX;
  MsdCurve msd;                                // after drift removal
  std::vector<double> mean_flow_displacement;  // |<dr>|(tau) before drift removal (fig. 4 axis)
  ExponentFit exponent;                        // its gamma_err and interval: the sandwich
  // The MSD the exponent was fitted to: at exponent.lags, over the exponent.tracks_used tracks
  // that cover every one of them (msd above averages all tracks present at each lag, whose
  // number msd.pairs gives: the two differ where tracks end early).
  std::vector<double> fitted_msd;
  LocalSlope slope;
  std::optional<CrossoverFit> crossover;
  long displacement_count = 0;
  double displacement_sd = 0.0;
  QGaussianFit q_fit;
  // q <= 0: the support's edge moves with the parameters, the maximum-likelihood q is not
  // regular and its standard error is unreliable (+-2 SE covers 72% at q = -3): flagged, and the
  // link gives no verdict.
  bool q_regular = true;
  TrackBootstrap bootstrap;  // resamples == 0 when FitOptions::bootstrap == 0
  // The errors the link uses: the track bootstrap's where it is valid, else the sandwich and
  // the observed information; error_method names them.
  double gamma_err = 0.0, gamma_ci_low = 0.0, gamma_ci_high = 0.0, q_err = 0.0;
  std::string error_method;
  HistogramQFit histogram_fit;
  Histogram linear_pdf, log_pdf;  // of the normalised displacements
  LinkTest link;
};

struct FitAnalysis {
  std::string source;
  ReadSummary read;
  long tracks = 0;
  long frames = 0;
  double t0 = 0.0, frame_dt = 1.0;
  std::size_t samples = 0;
  long reference_frame = 0;
  double t_ref = 0.0;
  long displacement_lag = 0;
  Velocity drift;  // removed (zero when drift removal is off)
  long flow_cells = 0;
  int read_passes = 1;  // 2: read once per axis (FitOptions::one_axis_from_bytes)
  std::vector<AxisAnalysis> axes;
};

[[nodiscard]] FitAnalysis analyse_trajectories(const std::filesystem::path& file,
                                               const FitOptions& settings);
// Whether analyse_trajectories reads `file` once per axis (FitOptions::one_axis_from_bytes: a
// regular file that large, without local_flow_cell and read.max_jump).
[[nodiscard]] bool reads_once_per_axis(const std::filesystem::path& file,
                                       const FitOptions& settings);
// The same on a stream (`source` names it in messages): the Python module's tracks, written
// as the CSV the command would read.
[[nodiscard]] FitAnalysis analyse_trajectories(std::istream& in,
                                               const std::string& source,
                                               const FitOptions& settings);
// The same on tracks already in memory (`source` names them in messages).
[[nodiscard]] FitAnalysis analyse_tracks(TrackSet tracks, const FitOptions& settings);

}  // namespace anomdiff::stats
