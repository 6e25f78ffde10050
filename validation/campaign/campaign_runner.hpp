// Runs a campaign: every unfinished run of the spec, distributed over MPI ranks (when built with
// MPI and launched by mpirun) or over `jobs` local worker processes (fork: each runs its share
// in a copy of this process and reports how it ended through a pipe), then the merge on rank 0.
// Static assignment: the runs of seed index k (all orifices: one prepared pile, DIR/piles/,
// serves them) go to rank/worker k mod N, so the division of work depends only on the spec and
// N, and the merge (in seed order) not at all.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "validation/campaign/campaign_spec.hpp"

namespace anomdiff::validation {

struct CampaignOptions {
  int jobs = 1;             // local worker processes when not under mpirun
  int threads_per_run = 1;  // OpenMP threads of each run (dem::OutputParams::threads)
  bool quiet = true;        // no progress on stderr
  // What made the merge (cli/provenance.hpp: program, version, commit, command line, units),
  // recorded in merged/campaign.json; null: none. It describes the invocation that merged, not
  // the physics, so a resume by another command line or build is checked on the spec and each
  // run's config.json alone, never on it.
  nlohmann::json provenance;
};

// Throws std::invalid_argument naming the field for jobs or threads_per_run below 1.
void validate(const CampaignOptions& options);

// Thrown when SIGINT or SIGTERM stopped the campaign: every interrupted run wrote a checkpoint;
// running the same command again resumes (the CLI exits with 130).
struct CampaignInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs (or resumes) every unfinished run; finished runs are never recomputed; MPI when built
// with it and launched under mpirun, else `jobs` local processes. Then merges (rank 0):
// DIR/merged/ (validation/campaign/campaign_merge.hpp) and DIR/campaign_timing.json.
// Throws std::invalid_argument for a bad spec or execution, or a run directory made with other
// settings (naming the run and the setting), before any run starts; a failed run's exception
// (its message prefixed with the run's name) or std::runtime_error naming the failed worker;
// CampaignInterrupted.
void run_campaign(const CampaignSpec& spec,
                  const std::filesystem::path& dir,
                  const CampaignOptions& execution);

}  // namespace anomdiff::validation
