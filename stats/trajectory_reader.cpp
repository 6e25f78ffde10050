#include "stats/trajectory_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/errors.hpp"
#include "stats/format_parsers.hpp"
#include "stats/h5md_reader.hpp"
#include "stats/input_source.hpp"
#include "stats/number_parsing.hpp"
#include "stats/trajectory_stream.hpp"

namespace anomdiff::stats {

TrajectoryFormat parse_format_name(std::string_view name) {
  if (name == "auto") return TrajectoryFormat::kAuto;
  if (name == "csv") return TrajectoryFormat::kCsv;
  if (name == "trackpy") return TrajectoryFormat::kTrackpy;
  if (name == "lammps") return TrajectoryFormat::kLammps;
  if (name == "xyz") return TrajectoryFormat::kXyz;
  if (name == "h5md") return TrajectoryFormat::kH5md;
  throw std::invalid_argument("ReadOptions.format '" + std::string(name) +
                              "' is not one of auto, csv, trackpy, lammps, xyz, h5md");
}

const char* format_name(TrajectoryFormat format) noexcept {
  switch (format) {
    case TrajectoryFormat::kAuto:
      return "auto";
    case TrajectoryFormat::kCsv:
      return "csv";
    case TrajectoryFormat::kTrackpy:
      return "trackpy";
    case TrajectoryFormat::kLammps:
      return "lammps";
    case TrajectoryFormat::kXyz:
      return "xyz";
    case TrajectoryFormat::kH5md:
      return "h5md";
  }
  return "unknown";
}

Window parse_window(std::string_view text) {
  const std::string shown(text);
  auto bad = [&](const char* why) {
    return std::invalid_argument("ReadOptions.window '" + shown + "': " + why +
                                 " (expected x0:x1,y0:y1, e.g. -5:5,10:20)");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) throw bad("no comma between the x and y ranges");
  double v[4];
  const std::string_view parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int i = 0; i < 2; ++i) {
    const std::size_t colon = parts[i].find(':');
    if (colon == std::string_view::npos) throw bad("a range lacks its ':'");
    const ParsedNumber lo = parse_finite_double(trim(parts[i].substr(0, colon)));
    const ParsedNumber hi = parse_finite_double(trim(parts[i].substr(colon + 1)));
    if (lo.error || hi.error) throw bad("a bound is not a finite number");
    v[2 * i] = lo.value;
    v[2 * i + 1] = hi.value;
  }
  Window w{v[0], v[1], v[2], v[3]};
  if (!(w.x1 > w.x0 && w.y1 > w.y0)) throw bad("each range must have x1 > x0");
  return w;
}

void validate(const ReadOptions& options) {
  if (!(std::isfinite(options.dt) && options.dt > 0.0)) {
    throw InvalidParameter("read_trajectories", "ReadOptions.dt", options.dt,
                           "must be finite and > 0");
  }
  if (!(options.dt >= 1.0 / kMaxInputMagnitude && options.dt <= kMaxInputMagnitude)) {
    throw InvalidParameter("read_trajectories", "ReadOptions.dt", options.dt,
                           "must be in [1e-100, 1e100] (stats/number_parsing.hpp)");
  }
  if (!(options.length_scale > 0.0) || !std::isfinite(options.length_scale)) {
    throw InvalidParameter("read_trajectories", "ReadOptions.length_scale", options.length_scale,
                           "must be finite and > 0");
  }
  if (!(options.max_jump > 0.0)) {
    throw InvalidParameter("read_trajectories", "ReadOptions.max_jump", options.max_jump,
                           "must be > 0");
  }
  if (options.window &&
      !(options.window->x1 > options.window->x0 && options.window->y1 > options.window->y0)) {
    throw std::invalid_argument("read_trajectories: the window is empty");
  }
  if (options.one_axis && std::isfinite(options.max_jump)) {
    throw InvalidParameter("read_trajectories", "ReadOptions.max_jump", options.max_jump,
                           "must be infinite when only one coordinate is kept (ReadOptions."
                           "one_axis): a jump's length needs both");
  }
}

TrajectoryFormat detect_format(std::string_view first_line) {
  const std::string_view line = trim(first_line);
  if (line.substr(0, 5) == "ITEM:") return TrajectoryFormat::kLammps;
  if (line.substr(0, 4) == "\x89HDF") return TrajectoryFormat::kH5md;
  // XYZ: the first line is the number of atoms, alone
  if (!line.empty() && line.find_first_not_of("0123456789") == std::string_view::npos) {
    return TrajectoryFormat::kXyz;
  }
  std::vector<std::string_view> names;
  split_fields(line, ',', names);
  auto has = [&](std::string_view n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  if (has("frame") && has("particle")) return TrajectoryFormat::kTrackpy;
  if (has("id") && has("t")) return TrajectoryFormat::kCsv;
  return TrajectoryFormat::kAuto;
}

namespace detail {
void truncated_record(ParseContext& ctx, long line, const std::string& what) {
  if (ctx.options.strict) {
    throw TrajectoryInputError(ctx.source, line, what + " (ReadOptions.strict)");
  }
  ctx.summary.warnings.push_back(ctx.source + ":" + std::to_string(line) + ": " + what +
                                 "; dropped");
}
}  // namespace detail

namespace {

// With a stream, the samples go there and no tracks are returned (SampleCollector::stream_to).
TrackSet read_lines(std::istream& in,
                    const std::string& source,
                    const ReadOptions& options,
                    ReadSummary* summary,
                    detail::SampleStream* stream);

TrackSet read_text(std::istream& in,
                   const std::string& source,
                   const ReadOptions& options,
                   ReadSummary* summary,
                   detail::SampleStream* stream) {
  try {
    return read_lines(in, source, options, summary, stream);
  } catch (const LineTooLong& e) {
    throw TrajectoryInputError(source, e.line(),
                               "line longer than " + std::to_string(e.limit()) +
                                   " bytes, the limit of a trajectory line (not a text file?)");
  }
}

}  // namespace

TrackSet read_trajectories(std::istream& in,
                           const std::string& source,
                           const ReadOptions& options,
                           ReadSummary* summary) {
  return read_text(in, source, options, summary, nullptr);
}

namespace {

TrackSet read_lines(std::istream& in,
                    const std::string& source,
                    const ReadOptions& options,
                    ReadSummary* summary,
                    detail::SampleStream* stream) {
  validate(options);
  ReadSummary local;
  ReadSummary& s = summary != nullptr ? *summary : local;
  s = ReadSummary{};
  LineReader lines(in);
  std::string_view first;
  bool found = false;
  while (lines.next(first)) {
    if (!trim(first).empty()) {
      found = true;
      break;
    }
  }
  if (!found) throw TrajectoryInputError(source, 0, "empty file");
  TrajectoryFormat format = options.format;
  if (format == TrajectoryFormat::kAuto) {
    format = detect_format(first);
    if (format == TrajectoryFormat::kAuto) {
      throw TrajectoryInputError(source, lines.line_number(),
                                 "cannot detect the format: the first line is neither a CSV "
                                 "header with id,t nor with frame,particle, nor 'ITEM:', nor "
                                 "an XYZ atom count");
    }
  }
  if (format == TrajectoryFormat::kH5md) {
    throw TrajectoryInputError(source, 0,
                               "H5MD (HDF5) is read from a file, not from a stream or a "
                               "compressed file (HDF5 needs to seek)");
  }
  s.format = format;
  detail::SampleCollector collector(source, options);
  collector.stream_to(stream);
  detail::WorkerPool pool(core::resolve_thread_count(options.threads));
  detail::ParseContext ctx{lines, source, options, collector, s, pool};
  if (format == TrajectoryFormat::kLammps) {
    detail::parse_lammps_dump(ctx, first);
  } else if (format == TrajectoryFormat::kXyz) {
    detail::parse_xyz(ctx, first);
  } else {
    detail::parse_csv(ctx, format, first);
  }
  s.lines = lines.line_number();
  if (stream != nullptr) {
    collector.finish_stream(s, lines.line_number());
    return {};
  }
  return collector.finish(s, lines.line_number());
}

}  // namespace

TrackSet read_trajectories(const std::filesystem::path& path,
                           const ReadOptions& options,
                           ReadSummary* summary) {
  if (options.format == TrajectoryFormat::kH5md ||
      (options.format == TrajectoryFormat::kAuto && is_hdf5_file(path))) {
    return read_h5md(path, options, summary);
  }
  InputSource input(path);  // "-": standard input; gzip decompressed on the fly
  return read_trajectories(input.stream(), input.name(), options, summary);
}

namespace detail {

void stream_trajectories(const std::filesystem::path& path,
                         const ReadOptions& options,
                         SampleStream& stream,
                         ReadSummary& summary) {
  if (options.format == TrajectoryFormat::kH5md ||
      (options.format == TrajectoryFormat::kAuto && is_hdf5_file(path))) {
    stream_h5md(path, options, stream, summary);
    return;
  }
  InputSource input(path);
  static_cast<void>(read_text(input.stream(), input.name(), options, &summary, &stream));
}

void stream_trajectories(std::istream& in,
                         const std::string& source,
                         const ReadOptions& options,
                         SampleStream& stream,
                         ReadSummary& summary) {
  static_cast<void>(read_text(in, source, options, &summary, &stream));
}

}  // namespace detail

}  // namespace anomdiff::stats
