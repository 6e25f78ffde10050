// `anomdiff msd FILE`: the MSD of both axes as a table (CSV with '#' comment lines) and JSON.
// The aging kind is computed in one streaming pass that keeps no sample
// (stats/streaming_msd.hpp): a dump of any length in a few words per particle and per frame,
// its rows in time order (a file whose rows are not is read whole instead, with a warning). The
// time-averaged kind needs each track whole: the tracks are read (16 bytes a sample) and
// analysed as `fit` does.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>

#include "cli/atomic_output.hpp"
#include "cli/commands.hpp"
#include "cli/fit_report.hpp"
#include "cli/msd_report.hpp"
#include "cli/option_checks.hpp"
#include "cli/provenance.hpp"
#include "cli/trajectory_options.hpp"

namespace anomdiff::cli {

namespace {

void write_table(std::ostream& out, const MsdArgs& args, const MsdTable& t) {
  const stats::StreamedAgingMsd& r = t.r;
  const stats::MsdCurve& x = r.axes[0];
  const stats::MsdCurve& y = r.axes[1];
  // The file's name goes in whole (a fixed buffer would cut a long path); numbers by printf.
  out << "# anomdiff msd: " << args.read.file << " (" << stats::format_name(r.read.format)
      << "): " << stats::msd_kind_name(x.kind) << " MSD";
  char line[256];
  if (x.kind == stats::MsdKind::kAging) {
    std::snprintf(line, sizeof line, " from t_ref = %.17g (frame %ld), %s", r.t_ref,
                  r.reference_frame, t.streamed ? "one streaming pass" : "from the tracks read");
    out << line;
  }
  std::snprintf(line, sizeof line, "\n# %ld particles, %ld tracks, %ld frames, frame dt = %.17g; ",
                r.read.particles, r.tracks, r.n_frames, r.frame_dt);
  out << line;
  if (args.read.no_drift) {
    out << "no drift removal\n";
  } else {
    std::snprintf(line, sizeof line, "mean drift removed (vx = %.17g, vy = %.17g)\n", r.drift.vx,
                  r.drift.vy);
    out << line;
  }
  out << "# count: the tracks (aging) or displacement pairs (time-averaged) averaged at the lag\n";
  out << "lag,tau,msd_x,msd_y,count,mean_dx,mean_dy\n";
  for (std::size_t i = 0; i < x.lags.size(); ++i) {
    std::snprintf(line, sizeof line, "%ld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", x.lags[i],
                  x.tau[i], x.msd[i], y.msd[i], x.pairs[i], x.mean_displacement[i],
                  y.mean_displacement[i]);
    out << line;
  }
}

void run_msd(const MsdArgs& args) {
  // A line on a terminal before a read that may take a while (a few seconds a GB); nothing on
  // a pipe or a log, or with --quiet.
  if (!args.read.quiet && ::isatty(STDERR_FILENO)) {
    std::fprintf(stderr, "msd: %s %s\n", args.read.msd == "aging" ? "streaming" : "reading",
                 args.read.file.c_str());
  }
  const MsdTable t = compute_msd_table(args);
  for (const std::string& w : t.r.read.warnings) std::cerr << "anomdiff: warning: " << w << '\n';
  if (args.csv_path.empty()) {
    write_table(std::cout, args, t);
    std::cout.flush();
  } else {
    AtomicOutput out(args.csv_path);
    write_table(out.stream(), args, t);
    out.commit();
  }
  if (!args.read.json_path.empty()) {
    AtomicOutput out(args.read.json_path);
    nlohmann::json j = msd_json(args, t);
    j["provenance"] = provenance(kFitUnits);
    out.stream() << j.dump(2) << '\n';
    out.commit();
  }
}

}  // namespace

void add_msd_command(CLI::App& app) {
  auto args = std::make_shared<MsdArgs>();
  CLI::App* cmd = app.add_subcommand(
      "msd",
      "MSD of both axes as a table; the aging kind in one streaming pass that keeps no sample");
  add_trajectory_options(*cmd, args->read);
  cmd->add_option("--kind", args->read.msd,
                  "aging (streamed: the rows in time order) or time-averaged (reads the tracks)")
      ->capture_default_str();
  cmd->add_option("--max-lag", args->max_lag, "largest lag in frames (0: every lag)")
      ->capture_default_str()
      ->check(integer_in(0, std::numeric_limits<long>::max()));
  cmd->add_option("--csv", args->csv_path, "write the table to this file (default: stdout)");
  cmd->add_option("--json", args->read.json_path, "also write the table and settings as JSON");
  cmd->add_flag("--quiet", args->read.quiet, "no progress line on stderr (shown on a terminal)");
  cmd->callback([args] { run_msd(*args); });
}

}  // namespace anomdiff::cli
