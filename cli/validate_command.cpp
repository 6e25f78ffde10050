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

struct ValidateArgs {
  bool quick = false;
  bool full = false;
  std::string out_dir = "validation-report";
  unsigned long long seed = validation::ValidationOptions{}.seed;
  std::string campaign_dir;
  int jobs = validation::ValidationOptions{}.jobs;
  bool no_verification = false;
  bool quiet = false;
  std::string sensitivity;
};

void run_validate(const ValidateArgs& args) {
  validation::ValidationOptions options;
  options.full = args.full;
  options.seed = args.seed;
  options.out_dir = args.out_dir;
  options.campaign_dir = args.campaign_dir;
  options.jobs = args.jobs;
  options.verification = !args.no_verification;
  options.quiet = args.quiet;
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
  cmd->add_flag("--full", args->full, "full-scale run")->excludes(quick);
  cmd->add_option("--out", args->out_dir, "report directory (report.md, claims.json, ...)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of every stochastic case")->capture_default_str();
  cmd->add_option("--campaign", args->campaign_dir,
                  "analyse the silo runs in this directory (a campaign, or `anomdiff silo` "
                  "output directories) instead of running the campaign");
  cmd->add_option("--jobs", args->jobs, "local processes for the campaign's runs")
      ->capture_default_str();
  cmd->add_flag("--no-verification", args->no_verification,
                "only the paper's claims (e.g. re-analysing a campaign with --campaign)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr");
  cmd->add_option("--sensitivity", args->sensitivity,
                  "sensitivity.json of `anomdiff sensitivity`: claims that flip between readings "
                  "become 'depends on the reading'");
  cmd->callback([args] { run_validate(*args); });
}

}  // namespace anomdiff::cli
