// `anomdiff validate`: the verification and validation report (validation/validate.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/provenance.hpp"
#include "cli/version.hpp"
#include "validation/validate.hpp"

namespace anomdiff::cli {

namespace {

// The flags of plain type are bound to the options fields themselves; the paths are read as
// strings (CLI11 would print a path's default quoted) and the negated flag is turned around.
struct ValidateArgs {
  validation::ValidationOptions options;
  bool quick = false;
  std::string out_dir = "validation-report";
  std::string campaign_dir;
  bool no_verification = false;
  std::string sensitivity;
};

void run_validate(const ValidateArgs& args) {
  validation::ValidationOptions options = args.options;
  options.out_dir = args.out_dir;
  options.campaign_dir = args.campaign_dir;
  options.verification = !args.no_verification;
  options.sensitivity = args.sensitivity;
  options.commit = kGitCommit;
  options.provenance = provenance(kClaimsUnits);
  const validation::Report report = validation::run_and_write_report(options);
  std::printf("%-4s %-13s %s\n", "id", "verdict", "claim");
  for (const validation::Claim& claim : report.claims) {
    std::printf("%-4d %-13s %s\n", claim.id, std::string(to_string(claim.verdict)).c_str(),
                claim.claim.c_str());
  }
  int failed_checks = 0;
  for (const validation::Check& check : report.checks) {
    if (check.verdict != validation::Verdict::kHolds) ++failed_checks;
  }
  std::printf("%zu verification checks, %d not holding; report: %s/report.md\n",
              report.checks.size(), failed_checks, args.out_dir.c_str());
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Run the verification suite and the seed paper's claims; write a report");
  auto* quick = cmd->add_flag("--quick", args->quick, "reduced-scale run (the default)");
  cmd->add_flag("--full", args->options.full, "full-scale run")->excludes(quick);
  cmd->add_option("--out", args->out_dir, "report directory (report.md, claims.json, ...)")
      ->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "seed of every stochastic case")
      ->capture_default_str();
  cmd->add_option("--campaign", args->campaign_dir,
                  "analyse the silo runs in this directory (a campaign, or `anomdiff silo` "
                  "output directories) instead of running the campaign");
  cmd->add_option("--jobs", args->options.jobs, "local processes for the campaign's runs")
      ->capture_default_str();
  cmd->add_flag("--no-verification", args->no_verification,
                "only the paper's claims (e.g. re-analysing a campaign with --campaign)");
  cmd->add_flag("--quiet", args->options.quiet, "no progress lines on stderr");
  cmd->add_option("--sensitivity", args->sensitivity,
                  "sensitivity.json of `anomdiff sensitivity`: claims that flip between readings "
                  "become 'depends on the reading'");
  cmd->callback([args] { run_validate(*args); });
}

}  // namespace anomdiff::cli
