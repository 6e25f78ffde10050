// The per-format parsers behind read_trajectories (internal). Each reads the rest of the input
// after the first non-empty line, which the dispatcher has already consumed for detection.
#pragma once

#include <string>
#include <string_view>

#include "stats/line_reader.hpp"
#include "stats/sample_collector.hpp"
#include "stats/trajectory_reader.hpp"
#include "stats/worker_pool.hpp"

namespace anomdiff::stats::detail {

struct ParseContext {
  LineReader& lines;
  const std::string& source;
  const ReadOptions& options;
  SampleCollector& collector;
  ReadSummary& summary;
  WorkerPool& pool;  // for parsing rows in parallel
};

// `format` is kCsv or kTrackpy; `header` is the first non-empty line.
void parse_csv(ParseContext& ctx, TrajectoryFormat format, std::string_view header);
// `first` is the first non-empty line ("ITEM: ...").
void parse_lammps_dump(ParseContext& ctx, std::string_view first);
// `first` is the first non-empty line (an XYZ frame's atom count).
void parse_xyz(ParseContext& ctx, std::string_view first);

// Handles a truncated last record: a warning (its data dropped) or, with strict, an error.
void truncated_record(ParseContext& ctx, long line, const std::string& what);

}  // namespace anomdiff::stats::detail
