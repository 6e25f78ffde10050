// The `anomdiff fit` settings as the command line gives them, and the JSON report built from
// them and the analysis: shared by the command (cli/fit_command.cpp) and the Python module
// (python/), so that `anomdiff.fit(...)` returns the same document as `anomdiff fit --json`.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "stats/fit_analysis.hpp"

namespace anomdiff::cli {

struct FitArgs {
  std::string file;
  std::string format = "auto";
  double dt = 1.0;
  std::optional<double> fps;  // --fps: frames per second, dt = 1/fps (trackpy's emsd)
  double mpp = 1.0;           // --mpp: length per position unit (microns per pixel)
  std::string window;
  std::optional<double> t_ref;
  std::string msd = "aging";
  std::string lags;
  long lag = 0;
  std::string json_path;
  std::string plots_dir;
  int bootstrap = 200;
  std::uint64_t seed = 1;
  double max_jump = std::numeric_limits<double>::infinity();
  bool strict = false;
  bool no_drift = false;
  double local_flow = 0.0;
  double level = 0.95;
  int threads = 0;
  bool quiet = false;  // --quiet: no progress lines on stderr
};

// The analysis' settings; throws std::invalid_argument / InvalidParameter naming the option.
[[nodiscard]] stats::FitOptions fit_settings(const FitArgs& args);

// The document `anomdiff fit --json` writes.
// The texts the analysis carries into the report (the read's warnings, the link's notes and
// reasons) with the command's flag names for the options fields they cite (cli/field_flags.hpp).
void name_flags(stats::FitAnalysis& a);

[[nodiscard]] nlohmann::json fit_json(const FitArgs& args, const stats::FitAnalysis& analysis);

}  // namespace anomdiff::cli
