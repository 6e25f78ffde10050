#include "cli/msd_report.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include "stats/drift.hpp"
#include "stats/input_source.hpp"
#include "stats/msd.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::cli {

namespace {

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

// The aging MSD in one streaming pass; a regular file whose rows are not in time order is read
// whole instead (with a warning), a stream cannot be read twice and is refused.
MsdTable aging(const MsdArgs& args, const stats::FitOptions& s) {
  stats::StreamingMsdOptions o;
  o.t_ref = s.t_ref;
  o.max_lag = args.max_lag;
  o.remove_drift = s.remove_drift;
  try {
    return {stats::stream_aging_msd(args.read.file, s.read, o), true};
  } catch (const stats::RowsNotInTimeOrder& e) {
    // Standard input, a FIFO or a device cannot be read a second time.
    std::error_code ec;
    if (stats::is_standard_input(args.read.file) ||
        !std::filesystem::is_regular_file(args.read.file, ec)) {
      throw std::invalid_argument(std::string(e.what()) +
                                  "; from a regular file the tracks would be read instead");
    }
    MsdTable t = from_tracks(args, s);
    t.r.read.warnings.insert(
        t.r.read.warnings.begin(),
        std::string(e.what()) + ": the tracks were read whole instead (16 bytes a sample)");
    return t;
  }
}

}  // namespace

MsdTable compute_msd_table(const MsdArgs& args) {
  if (args.read.msd != "aging" && args.read.msd != "time-averaged") {
    throw std::invalid_argument("--kind '" + args.read.msd +
                                "' is not one of aging, time-averaged");
  }
  stats::FitOptions s = fit_settings(args.read);
  s.read.threads = s.threads;
  if (s.kind == stats::MsdKind::kTimeAveraged && s.t_ref) {
    throw std::invalid_argument(
        "--t-ref is the aging MSD's reference; the time-averaged MSD averages over every start");
  }
  return s.kind == stats::MsdKind::kAging ? aging(args, s) : from_tracks(args, s);
}

nlohmann::json msd_json(const MsdArgs& args, const MsdTable& t) {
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
  return j;
}

}  // namespace anomdiff::cli
