// The `anomdiff msd` settings, its computation and its JSON report: shared by the command
// (cli/msd_command.cpp) and the Python module (anomdiff.msd), so that both give one document.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "cli/fit_report.hpp"
#include "stats/streaming_msd.hpp"

namespace anomdiff::cli {

struct MsdArgs {
  FitArgs read;  // the file, how it is read, --t-ref, --no-drift, --threads; msd is --kind
  long max_lag = 0;
  std::string csv_path;
};

// Both axes' curves and what they were computed from, whichever the kind.
struct MsdTable {
  stats::StreamedAgingMsd r;  // for the time-averaged kind filled from the read tracks
  bool streamed = false;
};

// The aging kind in one streaming pass (a file whose rows are not in time order read whole
// instead, with a warning among the read's); the time-averaged kind from the tracks read whole.
// Throws std::invalid_argument naming the option for a bad --kind or a time-averaged --t-ref,
// and what the readers and stats::stream_aging_msd throw.
[[nodiscard]] MsdTable compute_msd_table(const MsdArgs& args);

// The document `anomdiff msd --json` writes, without its provenance.
[[nodiscard]] nlohmann::json msd_json(const MsdArgs& args, const MsdTable& table);

}  // namespace anomdiff::cli
