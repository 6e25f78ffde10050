// anomdiff: verified numerics of anomalous diffusion in granular flow.
#include <CLI/CLI.hpp>
#include <string>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "cli/run_guarded.hpp"
#include "cli/version.hpp"

int main(int argc, char** argv) {
  anomdiff::cli::record_command_line(argc, argv);
  CLI::App app{
      "anomdiff: verified numerics of anomalous diffusion in granular flow\n"
      "(nonlinear diffusion equation, q-Gaussian statistics, 2D silo DEM)",
      "anomdiff"};
  app.set_version_flag("--version", std::string("anomdiff ") + anomdiff::cli::kVersion +
                                        " (commit " + anomdiff::cli::kGitCommit + ", build type " +
                                        anomdiff::cli::kBuildType + ")");
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 internal error, 2 usage or input error, "
      "3 numerical failure, 4 I/O error (docs/cli.md).");

  anomdiff::cli::add_qgaussian_command(app);
  anomdiff::cli::add_nlde_command(app);
  anomdiff::cli::add_fit_command(app);
  anomdiff::cli::add_msd_command(app);
  anomdiff::cli::add_silo_command(app);
  anomdiff::cli::add_validate_command(app);
  anomdiff::cli::add_sensitivity_command(app);
  anomdiff::cli::add_campaign_command(app);

  return anomdiff::cli::parse_and_run(app, argc, argv);
}
