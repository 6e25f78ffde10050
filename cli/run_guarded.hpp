// Runs a CLI action and turns every exception into one line on stderr and an exit code.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace CLI {
class App;
}

namespace anomdiff::cli {

// Parses argv into `app` (whose subcommand callbacks do the work) and maps the outcome:
// CLI11 help/version -> 0, CLI11 parse errors -> 2 (not CLI11's own 100+ codes, and in our
// `anomdiff: usage error: ...` format), std::invalid_argument (InvalidParameter, input
// errors) and std::domain_error -> 2, NumericalFailure -> 3, std::ios_base::failure and
// std::filesystem::filesystem_error -> 4, anything else -> 1. Before any subcommand runs, the
// paths it names are checked (cli/preflight.hpp). At the end standard output is flushed and
// checked: a run whose printed results were lost (`> /dev/full`) exits 4, not 0.
[[nodiscard]] int parse_and_run(CLI::App& app, int argc, char** argv);

// The message as printed on stderr: control bytes escaped (\xNN), each token (a run of
// non-blank bytes) longer than 200 bytes cut to its first 64 with "...(N bytes)", the whole at
// most 2000 bytes, and libstdc++'s uninformative ": iostream error" suffix dropped.
[[nodiscard]] std::string printable_message(std::string_view message);

}  // namespace anomdiff::cli
