// `anomdiff sensitivity`: how each silo verdict depends on the readings
// (validation/sensitivity.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "validation/sensitivity.hpp"

namespace anomdiff::cli {

namespace {

struct SensitivityArgs {
  std::string campaign, out = "sensitivity";
  std::vector<std::string> alternatives;  // "NAME=DIR"
  int runs = 0;
  bool quiet = false;
};

void run_sensitivity(const SensitivityArgs& a) {
  validation::SensitivityOptions options;
  options.default_campaign = a.campaign;
  options.runs = a.runs;
  options.quiet = a.quiet;
  for (const std::string& alt : a.alternatives) {
    const auto eq = alt.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == alt.size()) {
      throw std::invalid_argument("--alternative " + alt + ": expects NAME=DIR");
    }
    options.alternatives.push_back({alt.substr(0, eq), alt.substr(eq + 1)});
  }
  const validation::SensitivityTable t = validation::run_sensitivity(options);
  validation::write_sensitivity(t, a.out, provenance(kClaimsUnits));
  int flips = 0;
  for (const validation::SensitivityRow& r : t.rows) flips += r.flips ? 1 : 0;
  std::printf(
      "%zu claims, %d flip between readings (%d runs per orifice); table: %s/sensitivity.md\n",
      t.rows.size(), flips, t.runs, a.out.c_str());
}

}  // namespace

void add_sensitivity_command(CLI::App& app) {
  auto args = std::make_shared<SensitivityArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sensitivity",
      "Each silo claim's verdict under the default and the alternative readings (a table)");
  cmd->add_option("--campaign", args->campaign, "the default campaign (anomdiff campaign --out)")
      ->required();
  cmd->add_option("--alternative", args->alternatives,
                  "NAME=DIR: a campaign run with another reading, e.g. \"flat floor=camp_flat\"");
  cmd->add_option("--runs", args->runs,
                  "runs per orifice from each campaign (0: the fewest any campaign has)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "directory of sensitivity.md and sensitivity.json")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr");
  cmd->callback([args] { run_sensitivity(*args); });
}

}  // namespace anomdiff::cli
