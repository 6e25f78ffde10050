// The readers of stats/trajectory_reader.hpp with every kept sample handed to a SampleStream in
// file order instead of kept (internal: stats/streaming_msd.cpp is the consumer). The formats,
// the checks (duplicates, time order per id), the scaling and the window are the read's; the
// summary gets the read's line and sample counts, and the particles and splits are the stream's
// to count. Memory: a few words per particle id and per distinct time, none per sample.
#pragma once

#include <filesystem>
#include <istream>
#include <string>

#include "stats/sample_collector.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats::detail {

void stream_trajectories(const std::filesystem::path& path,
                         const ReadOptions& options,
                         SampleStream& stream,
                         ReadSummary& summary);
void stream_trajectories(std::istream& in,
                         const std::string& source,
                         const ReadOptions& options,
                         SampleStream& stream,
                         ReadSummary& summary);
// The H5MD part of the first (stats/h5md_reader.cpp).
void stream_h5md(const std::filesystem::path& path,
                 const ReadOptions& options,
                 SampleStream& stream,
                 ReadSummary& summary);

}  // namespace anomdiff::stats::detail
