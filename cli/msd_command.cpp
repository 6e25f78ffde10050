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
#include "cli/option_checks.hpp"
#include "cli/provenance.hpp"
#include "cli/trajectory_options.hpp"
#include "stats/drift.hpp"
#include "stats/input_source.hpp"
#include "stats/msd.hpp"
#include "stats/streaming_msd.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::cli {

namespace {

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

// The tracks read whole (16 bytes a sample), the drift removed as `fit` removes it, and the MSD
// of the settings' kind; for the aging kind from --t-ref's frame.
MsdTable from_tracks(const MsdArgs& args, const stats::FitOptions& s) {
  MsdTable t;
  stats::TrackSet tracks = stats::read_trajectories(args.read.file, s.read, &t.r.read);
  stats::MsdOptions m;
  m.kind = s.kind;
  m.max_lag = args.max_lag;
  m.threads = s.threads;
  if (s.t_ref) m.reference_frame = stats::reference_frame_of(tracks, *s.t_ref, "msd", "--t-ref");
  if (s.remove_drift) {
    t.r.drift = stats::mean_velocity(tracks);
    stats::remove_global_drift(tracks, t.r.drift);
  }
  for (stats::Axis a : stats::kAxes) {
    t.r.axes[static_cast<std::size_t>(a)] = stats::compute_msd(tracks, a, m);
  }
  t.r.t0 = tracks.t0;
  t.r.frame_dt = tracks.frame_dt;
  t.r.n_frames = tracks.n_frames;
  t.r.reference_frame = m.reference_frame;
  t.r.t_ref = tracks.time_of_frame(m.reference_frame);
  t.r.tracks = static_cast<long>(tracks.tracks.size());
  return t;
}

// The aging MSD in one streaming pass; a file whose rows are not in time order is read whole
// instead (with a warning), a stream cannot be read twice and is refused.
MsdTable aging(const MsdArgs& args, const stats::FitOptions& s) {
  stats::StreamingMsdOptions o;
  o.t_ref = s.t_ref;
  o.max_lag = args.max_lag;
  o.remove_drift = s.remove_drift;
  try {
    return {stats::stream_aging_msd(args.read.file, s.read, o), true};
  } catch (const stats::RowsNotInTimeOrder& e) {
    if (stats::is_standard_input(args.read.file)) {
      throw std::invalid_argument(std::string(e.what()) +
                                  "; from a file (not a stream) the tracks would be read instead");
    }
    MsdTable t = from_tracks(args, s);
    t.r.read.warnings.insert(t.r.read.warnings.begin(),
                             std::string(e.what()) +
                                 ": not frame-major, so the tracks were read whole instead of "
                                 "streamed (16 bytes a sample)");
    return t;
  }
}

void write_table(std::ostream& out, const MsdArgs& args, const MsdTable& t) {
  const stats::StreamedAgingMsd& r = t.r;
  const stats::MsdCurve& x = r.axes[0];
  const stats::MsdCurve& y = r.axes[1];
  char line[512];
  std::snprintf(line, sizeof line, "# anomdiff msd: %s (%s): %s MSD", args.read.file.c_str(),
                stats::format_name(r.read.format), stats::msd_kind_name(x.kind));
  out << line;
  if (t.streamed) {
    std::snprintf(line, sizeof line, " from t_ref = %.17g (frame %ld), one streaming pass", r.t_ref,
                  r.reference_frame);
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

nlohmann::json table_json(const MsdArgs& args, const MsdTable& t) {
  const stats::StreamedAgingMsd& r = t.r;
  const stats::MsdCurve& x = r.axes[0];
  nlohmann::json j;
  j["command"] = "msd";
  j["inputs"] = {{"file", args.read.file},
                 {"format", stats::format_name(r.read.format)},
                 {"lines", r.read.lines},
                 {"samples_read", r.read.samples_read},
                 {"samples_kept", r.read.samples_kept},
                 {"particles", r.read.particles},
                 {"tracks", r.tracks},
                 {"splits_at_gaps", r.read.splits_at_gaps},
                 {"splits_at_jumps", r.read.splits_at_jumps},
                 {"frames", r.n_frames},
                 {"t0", r.t0},
                 {"frame_dt", r.frame_dt},
                 {"streamed", t.streamed},
                 {"warnings", r.read.warnings}};
  j["settings"] = {{"kind", stats::msd_kind_name(x.kind)},
                   {"max_lag", args.max_lag},
                   {"drift_removed", !args.read.no_drift}};
  if (x.kind == stats::MsdKind::kAging) {
    j["settings"]["t_ref"] = r.t_ref;
    j["settings"]["reference_frame"] = r.reference_frame;
  }
  j["drift"] = {{"vx", r.drift.vx}, {"vy", r.drift.vy}};
  j["msd"] = {{"lag", x.lags},
              {"tau", x.tau},
              {"x", x.msd},
              {"y", r.axes[1].msd},
              {"count", x.pairs},
              {"mean_dx", x.mean_displacement},
              {"mean_dy", r.axes[1].mean_displacement}};
  j["provenance"] = provenance(kFitUnits);
  return j;
}

void run_msd(const MsdArgs& args) {
  if (args.read.msd != "aging" && args.read.msd != "time-averaged") {
    throw std::invalid_argument("--kind '" + args.read.msd +
                                "' is not one of aging, time-averaged");
  }
  stats::FitOptions s = fit_settings(args.read);
  s.read.threads = s.threads;
  if (s.kind == stats::MsdKind::kTimeAveraged && s.t_ref) {
    throw std::invalid_argument(
        "--t-ref is the aging MSD's reference; the time-averaged MSD "
        "averages over every start");
  }
  // A line on a terminal before a read that may take a while (a few seconds a GB); nothing on
  // a pipe or a log, or with --quiet.
  if (!args.read.quiet && ::isatty(STDERR_FILENO)) {
    std::fprintf(stderr, "msd: %s %s\n", s.kind == stats::MsdKind::kAging ? "streaming" : "reading",
                 args.read.file.c_str());
  }
  const MsdTable t = s.kind == stats::MsdKind::kAging ? aging(args, s) : from_tracks(args, s);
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
    out.stream() << table_json(args, t).dump(2) << '\n';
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
