// Each subcommand registers itself on the top-level app; its callback parses nothing more and
// calls the library. Commands hold no physics: they validate, call, and report.
#pragma once

namespace CLI {
class App;
}

namespace anomdiff::cli {

void add_qgaussian_command(CLI::App& app);
void add_nlde_command(CLI::App& app);
void add_fit_command(CLI::App& app);
void add_msd_command(CLI::App& app);
void add_silo_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_campaign_command(CLI::App& app);
void add_sensitivity_command(CLI::App& app);

}  // namespace anomdiff::cli
