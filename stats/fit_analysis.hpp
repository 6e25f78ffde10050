// The whole `anomdiff fit` analysis as one library call: read -> window -> drift removal ->
// MSD (named kind) -> gamma with its interval, local slope and crossover -> displacement PDF
// at a lag -> q by maximum likelihood (+ goodness of fit, LR test, histogram LSQ) -> the link
// gamma = 2/(3 - q). The CLI (cli/fit_command.cpp) only parses options and prints this.
#pragma once

#include <cstdint>
#include <filesystem>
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
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats {

struct FitSettings {
  ReadOptions read;
  bool remove_drift = true;      // subtract the global mean velocity per component
  double local_flow_cell = 0.0;  // > 0: subtract the coarse-grained local mean flow instead
  MsdKind kind = MsdKind::kAging;
  std::optional<double> t_ref;  // aging reference time; default: the first frame
  std::vector<long> lags;       // fit lags in frames; empty: automatic_lags
  long displacement_lag = 0;    // frames; 0: the geometric middle of the fitted lags
  int bootstrap = 0;            // q-fit bootstrap resamples
  std::uint64_t seed = 1;
  double level = 0.95;  // of the gamma interval and of the link's verdict
  int threads = 0;
};

// "A:B" (12 log-spaced lags from A to B) or "1,2,4,8" (frames). Throws std::invalid_argument.
[[nodiscard]] std::vector<long> parse_lags(std::string_view text);

struct AxisAnalysis {
  Axis axis = Axis::kX;
  MsdCurve msd;                                // after drift removal
  std::vector<double> mean_flow_displacement;  // |<dr>|(tau) before drift removal (fig. 4 axis)
  ExponentFit exponent;
  LocalSlope slope;
  std::optional<CrossoverFit> crossover;
  long displacement_count = 0;
  double displacement_sd = 0.0;
  QGaussianFit q_fit;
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
  std::vector<AxisAnalysis> axes;
};

[[nodiscard]] FitAnalysis analyse_trajectories(const std::filesystem::path& file,
                                               const FitSettings& settings);
// The same on tracks already in memory (`source` names them in messages).
[[nodiscard]] FitAnalysis analyse_tracks(TrackSet tracks, const FitSettings& settings);

}  // namespace anomdiff::stats
