// libFuzzer target for the trajectory readers: any input must either parse or raise
// std::invalid_argument (TrajectoryInputError, InvalidParameter); a crash, a sanitizer report,
// a hang or any other exception is a bug. ANOMDIFF_FUZZ_FORMAT picks the parser (0 auto,
// 1 csv, 2 trackpy, 3 lammps, 4 xyz, 5 gzip: the input through the gzip decoder of
// stats/input_source.hpp, then auto; 6 stream: auto, consumed by the streamed aging MSD of
// stats/streaming_msd.hpp instead of kept, from a reference time of 1); scripts/fuzz.sh builds
// one executable per parser.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "stats/input_source.hpp"
#include "stats/streaming_msd.hpp"
#include "stats/trajectory_reader.hpp"

#ifndef ANOMDIFF_FUZZ_FORMAT
#define ANOMDIFF_FUZZ_FORMAT 0
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using anomdiff::stats::TrajectoryFormat;
  constexpr TrajectoryFormat kFormats[] = {TrajectoryFormat::kAuto,    TrajectoryFormat::kCsv,
                                           TrajectoryFormat::kTrackpy, TrajectoryFormat::kLammps,
                                           TrajectoryFormat::kXyz,     TrajectoryFormat::kAuto,
                                           TrajectoryFormat::kAuto};
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  anomdiff::stats::ReadOptions options;
  options.format = kFormats[ANOMDIFF_FUZZ_FORMAT];
  options.max_jump = 5.0;  // exercise the splitting too
  try {
    if (ANOMDIFF_FUZZ_FORMAT == 6) {
      anomdiff::stats::StreamingMsdOptions msd;
      msd.t_ref = 1.0;  // a later reference: the grid's frame of it is found while streaming
      (void)anomdiff::stats::stream_aging_msd(in, "fuzz", options, msd);
    } else if (ANOMDIFF_FUZZ_FORMAT == 5) {
      anomdiff::stats::InputSource source(in, "fuzz");
      (void)anomdiff::stats::read_trajectories(source.stream(), "fuzz", options);
    } else {
      (void)anomdiff::stats::read_trajectories(in, "fuzz", options);
    }
  } catch (const std::invalid_argument&) {
    // the documented answer to bad input
  }
  return 0;
}
