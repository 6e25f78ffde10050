// Checks made after the command line is parsed and before any work (issue 14, items 10 and 14):
// every output it names can be created, and every input file it names exists and is not a
// folder, so a run never fails on its outputs after an hour of work.
#pragma once

namespace CLI {
class App;
}

namespace anomdiff::cli {

// For the subcommand parsed in `app`: the options --json, --csv, --plot and --prepare-pile
// (output files: core::check_writable), --out and --plots (output folders:
// core::check_writable_directory), the positional FILE and --profile (input files). Throws
// std::ios_base::failure (exit 4) naming the option, the path and the system's reason.
void check_paths(const CLI::App& app);

}  // namespace anomdiff::cli
