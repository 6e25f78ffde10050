#include "cli/trajectory_options.hpp"

#include <CLI/CLI.hpp>
#include <string>

#include "cli/option_checks.hpp"

namespace anomdiff::cli {

void add_trajectory_options(CLI::App& cmd, FitArgs& args) {
  cmd.add_option("FILE", args.file,
                 "trajectory file, '-' for standard input; .gz read as gzip "
                 "(docs/trajectory_formats.md)")
      ->required();
  cmd.add_option("--format", args.format, "auto, csv, trackpy, lammps, xyz or h5md")
      ->capture_default_str();
  cmd.add_option("--dt", args.dt, "time per frame (trackpy) or per step (dumps without ITEM: TIME)")
      ->capture_default_str();
  cmd.add_option("--fps", args.fps,
                 "frames per second of a frame-numbered file (trackpy): dt = 1/fps")
      ->check(finite_positive())
      ->excludes("--dt");
  cmd.add_option("--mpp", args.mpp,
                 "length per position unit, e.g. microns per pixel (trackpy's emsd mpp); "
                 "--window and --max-jump are in the scaled unit")
      ->capture_default_str()
      ->check(finite_positive());
  cmd.add_option("--window", args.window,
                 "keep samples in x0:x1,y0:y1 (tracks split where they leave)")
      ->check(CLI::Validator(
          [](std::string& text) {
            // An empty value would read as "no window": a typo must not widen the selection.
            return text.empty() ? std::string("is empty (expected x0:x1,y0:y1)") : std::string();
          },
          "x0:x1,y0:y1"));
  cmd.add_option("--t-ref", args.t_ref,
                 "reference time of the aging MSD (default: the first frame)")
      ->check(finite_number());
  cmd.add_option("--max-jump", args.max_jump, "split tracks at one-frame jumps longer than this");
  cmd.add_flag("--strict", args.strict, "a truncated last frame is an error, not a warning");
  cmd.add_flag("--no-drift", args.no_drift, "do not subtract the mean velocity");
  cmd.add_option("--threads", args.threads, "threads (0: all cores)")
      ->capture_default_str()
      ->check(integer_in(0, kMaxThreads));
}

}  // namespace anomdiff::cli
