// Runs a CLI action and turns every exception into one line on stderr and an exit code.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace anomdiff::cli {

// Parses argv into `app` (whose subcommand callbacks do the work) and maps the outcome:
// CLI11 help/version -> 0, CLI11 parse errors -> 2 (not CLI11's own 100+ codes),
// std::invalid_argument (InvalidParameter, input errors) and std::domain_error -> 2,
// NumericalFailure -> 3, std::ios_base::failure and std::filesystem::filesystem_error -> 4,
// anything else -> 1.
[[nodiscard]] int parse_and_run(CLI::App& app, int argc, char** argv);

}  // namespace anomdiff::cli
