// The merged result of a finished campaign, DIR/merged/ (docs/campaign.md):
//   campaign.json            the spec, every run (orifice, seed, directory, summary figures) and
//                            per orifice the flow rate's mean over runs +- its standard error
//   flow_rates.csv           one row per run
//   D<o>_velocity_field.csv  the coarse-grained v_y averaged over the runs of orifice o
//   D<o>_velocity_field.png  its evolution, fig. 1 of the seed paper (+ _plot.dat, .gp)
// Everything is computed in seed order from the runs' deterministic files, so the folder is
// byte-identical however the runs were distributed (ranks, jobs); no wall-clock figure in it.
// The one exception is campaign.json's "provenance" (the program, build and command line that
// merged, when given): every other key is byte-identical.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "validation/campaign/campaign_spec.hpp"

namespace anomdiff::validation {

// Writes DIR/merged/ whole: into DIR/merged.partial/, then renamed over DIR/merged. Throws
// std::runtime_error naming the first unfinished run, std::invalid_argument for a malformed
// run file. Returns campaign.json's content; `provenance`, unless null, becomes its
// "provenance" key.
nlohmann::json merge_campaign(const CampaignSpec& spec,
                              const std::filesystem::path& dir,
                              const nlohmann::json& provenance = nullptr);

// Mean and standard error of the mean (sample standard deviation / sqrt(n); 0 when n < 2).
struct MeanError {
  double mean = 0.0, error = 0.0;
  long n = 0;
};
[[nodiscard]] MeanError mean_and_error(const std::vector<double>& values);

}  // namespace anomdiff::validation
